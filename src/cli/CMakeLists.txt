# tptdg-figure: a thin main() over run(argc, argv), one file per subcommand.
add_executable(tptdg_figure
  main.cpp
  run.cpp
  scenario_options.cpp
  solve_command.cpp
  barrier_command.cpp
  simulate_command.cpp
  json_output.cpp
  figure_options.cpp
  render_command.cpp
  paper_command.cpp
  build_command.cpp
  animate_command.cpp
  report_command.cpp
)
set_target_properties(tptdg_figure PROPERTIES OUTPUT_NAME tptdg-figure RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(tptdg_figure PRIVATE tptdg_figures cxxopts::cxxopts nlohmann_json::nlohmann_json
                      $<BUILD_INTERFACE:tptdg_warnings>)
install(TARGETS tptdg_figure RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
