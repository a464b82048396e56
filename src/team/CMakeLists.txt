# The team layer tptdg::team (issue 8): many pursuers against many evaders, on top of the
# two-player solver: lenses, team barriers, the assignment (Boost.Graph matching, CBC set packing).
find_package(Boost 1.74 REQUIRED)
pkg_check_modules(CBC REQUIRED IMPORTED_TARGET cbc)
add_library(tptdg_team SHARED
  lens.cpp
  team_barrier.cpp
  assignment.cpp
  team_game.cpp
)
add_library(tptdg::team ALIAS tptdg_team)
set_target_properties(tptdg_team PROPERTIES EXPORT_NAME team OUTPUT_NAME tptdg_team
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(tptdg_team PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tptdg_team PUBLIC tptdg::solver PRIVATE Boost::headers PkgConfig::CBC $<BUILD_INTERFACE:tptdg_warnings>)
