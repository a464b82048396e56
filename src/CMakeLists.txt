# The solver library tptdg::solver: targets, the game, the attack point, barrier curves,
# strategies, simulation and scenarios; on top of tptdg::base (src/base/).
add_library(tptdg_solver SHARED
  expression.cpp
  expression_parser.cpp
  tape.cpp
  boundary.cpp
  radial_curve.cpp
  curve_projection.cpp
  target.cpp
  ellipse_target.cpp
  ellipsoid_target.cpp
  surface_mesh.cpp
  expression_target.cpp
  expression_target3.cpp
  polygon_target.cpp
  attack_point.cpp
  attack_point_ipopt.cpp
  attack_point_surface.cpp
  game.cpp
  capture_radius.cpp
  barrier_curve.cpp
  dispersal_curve.cpp
  strategy.cpp
  simulate.cpp
  thinned_trajectory.cpp
  scenario.cpp
  parse.cpp
)
add_library(tptdg::solver ALIAS tptdg_solver)
set_target_properties(tptdg_solver PROPERTIES EXPORT_NAME solver OUTPUT_NAME tptdg_solver
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(tptdg_solver PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(tptdg_solver PUBLIC cxx_std_20)  # the headers need C++20: so do their users
target_link_libraries(tptdg_solver
  PUBLIC tptdg::base
  PUBLIC Eigen3::Eigen
  PUBLIC yaml-cpp
  PRIVATE PkgConfig::IPOPT PkgConfig::GINAC Threads::Threads $<BUILD_INTERFACE:tptdg_warnings>)
