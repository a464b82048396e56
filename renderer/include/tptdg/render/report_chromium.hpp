#pragma once
/// \file
/// Headless Chromium as a subprocess: find it, run it with a hard time limit in a fresh profile,
/// print a page to PDF, and make the PDF's bytes reproducible.

#include <stdexcept>
#include <string>
#include <vector>

namespace tptdg::render {

/// Chromium started but failed: a non-zero exit, a crash, a time-out, or no output. Not a
/// tptdg::Error (the input was fine); the message is one line and quotes Chromium's last error.
class ChromiumFailure : public std::runtime_error {
 public:
  explicit ChromiumFailure(const std::string& message) : std::runtime_error(message) {}
};

/// Which Chromium to run and how long to let it.
struct ChromiumOptions {
  /// The executable; empty means $TPTDG_CHROMIUM, else /usr/bin/chromium, else chromium,
  /// chromium-browser or google-chrome on $PATH.
  std::string executable;
  /// Wall-clock limit for one Chromium run, in seconds; past it the whole process group is killed
  /// and ChromiumFailure thrown. Start-up alone takes about 2 s on a 2-core machine.
  double timeout_seconds = 60.0;
  /// Virtual time the page gets to settle before print_to_pdf() prints, in ms. Virtual time
  /// fast-forwards while the page is idle, so this costs little real time.
  int virtual_time_budget_ms = 5000;
};

/// The Chromium executable `options` selects; throws tptdg::Error ("... install it with
/// 'apt-get install chromium' ...") if there is none.
std::string find_chromium(const ChromiumOptions& options = {});

/// True if find_chromium() would succeed.
bool chromium_available(const ChromiumOptions& options = {});

/// The flags every run gets: headless, no GPU, the sandbox kept unless we run as root (where
/// Chromium cannot start with it), and no network: host names do not resolve, every request goes
/// to a proxy that refuses it (loopback included), no background networking, updates or sync.
std::vector<std::string> chromium_base_flags();

/// What one Chromium run left behind.
struct ChromiumRun {
  double seconds = 0.0;  ///< wall time
  std::string out;       ///< standard output (the DOM for --dump-dom)
  std::string err;       ///< standard error (the log for --enable-logging=stderr)
};

/// Runs Chromium with chromium_base_flags(), a fresh temporary --user-data-dir (and $HOME), then
/// `args`; kills its process group after options.timeout_seconds. Throws tptdg::Error if Chromium
/// is missing and ChromiumFailure on a time-out or a non-zero exit.
ChromiumRun run_chromium(const std::vector<std::string>& args, const ChromiumOptions& options = {});

/// Prints the HTML file `html_path` to the PDF file `pdf_path` (A4 unless the page's CSS says
/// otherwise, no header or footer from Chromium, a document outline from the headings, tagged),
/// then makes it reproducible with normalize_pdf(). Returns the wall time in seconds.
double print_to_pdf(const std::string& html_path, const std::string& pdf_path,
                    const ChromiumOptions& options = {});

/// What normalize_pdf() replaced.
struct PdfNormalization {
  int dates = 0;     ///< /CreationDate and /ModDate entries
  int node_ids = 0;  ///< "(nodeNNNNNNNN)" structure-element ids
};

/// Makes the bytes of a Chromium PDF depend only on the page: the digits of every /CreationDate
/// and /ModDate "D:YYYYMMDDHHmmSS" become a fixed date ($SOURCE_DATE_EPOCH if set, else
/// 1970-01-01) in UTC, and the tagged-PDF structure ids "(nodeN)", which are renderer-global DOM
/// node counters, become their rank among the document's ids (order kept, so the sorted /IDTree
/// stays sorted). Every replacement has the original's length, so the cross-reference offsets
/// stay valid.
PdfNormalization normalize_pdf(std::string& pdf);

}  // namespace tptdg::render
