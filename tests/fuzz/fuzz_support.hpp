#pragma once
// Shared by the libFuzzer targets: a private scratch directory holding copies of examples/ (so
// inputs can name example.yaml files by relative path), and writing an input to a file there
// for loaders that read files.

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace fuzz {

/// The scratch directory, made once per process: $TMPDIR/tptdg-fuzz-PID with examples/ copied in.
inline const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d =
        std::filesystem::temp_directory_path() / ("tptdg-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(TPTDG_SOURCE_DIR) / "examples")) {
      std::filesystem::copy_file(e.path(), d / e.path().filename(),
                                 std::filesystem::copy_options::overwrite_existing);
    }
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(scratch(), ec);
    });
    return d;
  }();
  return dir;
}

/// Writes the input to scratch()/`name` and returns that path.
inline std::string write_input(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const std::string path = (scratch() / name).string();
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                static_cast<std::streamsize>(size));
  return path;
}

}  // namespace fuzz
