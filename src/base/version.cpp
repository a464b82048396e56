#include "tptdg/version.hpp"

namespace tptdg {

std::string_view version() { return TPTDG_VERSION; }

}  // namespace tptdg
