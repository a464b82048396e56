# Private warning flags, linked with $<BUILD_INTERFACE:...> so they never leak into the export.
# -Wno-restrict: GCC 12 warns falsely on chained std::string operator+ at -O2 (GCC bug 105329).
add_library(tptdg_warnings INTERFACE)
target_compile_options(tptdg_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion -Wno-restrict $<$<BOOL:${TPTDG_WERROR}>:-Werror>)
