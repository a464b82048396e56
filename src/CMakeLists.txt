add_library(tptdg_solver SHARED
  version.cpp
  yaml_reader.cpp
  expression.cpp
  expression_parser.cpp
  tape.cpp
  format.cpp
  limits.cpp
  input_file.cpp
  boundary.cpp
  radial_curve.cpp
  curve_projection.cpp
  target.cpp
  ellipse_target.cpp
  expression_target.cpp
  attack_point.cpp
  attack_point_ipopt.cpp
  game.cpp
  barrier_curve.cpp
  strategy.cpp
  simulate.cpp
  scenario.cpp
  parse.cpp
)
add_library(tptdg::solver ALIAS tptdg_solver)
if(TPTDG_SANITIZE)
  target_sources(tptdg_solver PRIVATE sanitizer_suppressions.cpp)
endif()
set_target_properties(tptdg_solver PROPERTIES EXPORT_NAME solver OUTPUT_NAME tptdg_solver
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(tptdg_solver PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(tptdg_solver PRIVATE TPTDG_VERSION="${PROJECT_VERSION}")
target_compile_features(tptdg_solver PUBLIC cxx_std_20)  # the headers need C++20: so do their users
target_link_libraries(tptdg_solver
  PUBLIC Eigen3::Eigen
  PUBLIC yaml-cpp
  PRIVATE PkgConfig::IPOPT PkgConfig::GINAC Threads::Threads $<BUILD_INTERFACE:tptdg_warnings>)
