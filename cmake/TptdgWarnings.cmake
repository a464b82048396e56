# Private warning flags, linked with $<BUILD_INTERFACE:...> so they never leak into the export.
# -Wno-restrict: GCC 12 warns falsely on chained std::string operator+ at -O2 (GCC bug 105329).
# -Wno-maybe-uninitialized under the sanitizers: ASan's instrumentation makes GCC 12 see
# uninitialised members inside std::regex (used by cxxopts) and std::function.
add_library(tptdg_warnings INTERFACE)
target_compile_options(tptdg_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict> $<$<BOOL:${TPTDG_WERROR}>:-Werror>
                       $<$<AND:$<CXX_COMPILER_ID:GNU>,$<BOOL:${TPTDG_SANITIZE}>>:-Wno-maybe-uninitialized>)
