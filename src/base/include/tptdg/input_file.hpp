#pragma once
/// \file
/// Reading a file the user named: regular files only, at most limits::file_size bytes.

#include <string>

namespace tptdg {

/// The bytes of the regular file `path`. A device (/dev/zero), FIFO, directory, missing file or a
/// file over limits::file_size throws tptdg::Error naming it, before reading it.
std::string read_input_file(const std::string& path);

}  // namespace tptdg
