#pragma once
// Private helpers of the report generator: scratch directories and whole-file I/O.

#include <string>
#include <string_view>

namespace tptdg::render::detail {

/// A fresh directory under $TMPDIR (or /tmp), removed with its contents on destruction, and by
/// SIGINT or SIGTERM while it exists.
class TempDir {
 public:
  /// Creates "<tmp>/<prefix>XXXXXX"; throws tptdg::Error if it cannot.
  explicit TempDir(const std::string& prefix);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// The whole file as bytes; throws tptdg::Error naming `path` if it cannot be read.
std::string read_whole_file(const std::string& path);

/// Writes `bytes` to `path` (truncating); throws tptdg::Error naming `path` on failure.
/// Writes `bytes` to `path`; messages name `shown_as` if given (the final file, not its temporary).
void write_whole_file(const std::string& path, std::string_view bytes, const std::string& shown_as = "");

/// A file:// URL for the local path `path` (made absolute), percent-encoded.
std::string file_url(const std::string& path);

}  // namespace tptdg::render::detail
