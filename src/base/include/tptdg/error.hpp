#pragma once
/// \file
/// The one exception type for bad input or configuration.

#include <stdexcept>
#include <string>

namespace tptdg {

/// Bad input or configuration. The message names the offending field and the fix, fits on one
/// line, and is meant to be shown to the user as is. Numerical failures are not errors: they are
/// statuses in results.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace tptdg
