#pragma once
/// \file
/// The tool version, part of every figure's content hash.

#include <string_view>

namespace tptdg {

/// The project version, "MAJOR.MINOR.PATCH", as set in CMakeLists.txt.
std::string_view version();

}  // namespace tptdg
