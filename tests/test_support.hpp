#pragma once
// Small helpers the test suites share: scratch directories under the build tree, whole files.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

/// An empty directory build/tests/<suite>/<name>, made afresh.
inline std::filesystem::path scratch_dir(const std::string& suite, const std::string& name) {
  const std::filesystem::path p = std::filesystem::path(TPTDG_BINARY_DIR) / "tests" / suite / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

/// The bytes of a file ("" if it cannot be read).
inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
