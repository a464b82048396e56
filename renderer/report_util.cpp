#include "report_util.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "tptdg/error.hpp"
#include "tptdg/render/atomic_output.hpp"

namespace tptdg::render::detail {

namespace fs = std::filesystem;

TempDir::TempDir(const std::string& prefix) {
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = (tmp != nullptr && *tmp != '\0') ? tmp : "/tmp";
  pattern += "/" + prefix + "XXXXXX";
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  if (::mkdtemp(buffer.data()) == nullptr) {
    throw Error("cannot create a scratch directory '" + pattern + "': " + std::strerror(errno) +
                "; set $TMPDIR to a writable directory");
  }
  path_ = buffer.data();
  remove_on_interrupt(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
  forget_on_interrupt(path_);
}

std::string read_whole_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read '" + path + "': " + std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_whole_file(const std::string& path, std::string_view bytes, const std::string& shown_as) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw WriteError("cannot write '" + (shown_as.empty() ? path : shown_as) + "': " + std::strerror(errno));
}

std::string file_url(const std::string& path) {
  std::error_code ec;
  fs::path absolute = fs::absolute(path, ec);
  if (ec) absolute = path;
  const std::string text = absolute.lexically_normal().string();
  static const char* k_hex = "0123456789ABCDEF";
  std::string url = "file://";
  for (const unsigned char c : text) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '/' || c == '-' || c == '_' || c == '.' || c == '~';
    if (plain) {
      url += static_cast<char>(c);
    } else {
      url += '%';
      url += k_hex[c >> 4];
      url += k_hex[c & 0xF];
    }
  }
  return url;
}

}  // namespace tptdg::render::detail
