# Private warning flags, linked with $<BUILD_INTERFACE:...> so they never leak into the export.
add_library(tptdg_warnings INTERFACE)
target_compile_options(tptdg_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<BOOL:${TPTDG_WERROR}>:-Werror>)
