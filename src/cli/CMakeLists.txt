# The --format json documents, shared by the CLI and the Python package (python/), hence
# position-independent code.
add_library(tptdg_json_output STATIC json_output.cpp compare_json.cpp)
set_target_properties(tptdg_json_output PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(tptdg_json_output PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tptdg_json_output PUBLIC tptdg::solver tptdg::team tptdg_grid nlohmann_json::nlohmann_json
                      PRIVATE $<BUILD_INTERFACE:tptdg_warnings>)

# tptdg-figure: a thin main() over run(argc, argv), one file per subcommand. The subcommands are a
# static library of their own so the fuzzers (tests/fuzz) can call run() as main() does.
add_library(tptdg_cli STATIC
  run.cpp
  scenario_options.cpp
  solve_command.cpp
  barrier_command.cpp
  simulate_command.cpp
  figure_options.cpp
  render_command.cpp
  paper_command.cpp
  build_command.cpp
  animate_command.cpp
  report_command.cpp
  grid_command.cpp
  compare_command.cpp
)
target_include_directories(tptdg_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tptdg_cli PUBLIC tptdg_figures tptdg_grid tptdg_json_output cxxopts::cxxopts nlohmann_json::nlohmann_json
                      PRIVATE $<BUILD_INTERFACE:tptdg_warnings>)
# cxxopts' own parser instead of its std::regex patterns: each file that includes cxxopts.hpp would
# compile six regular expressions at start-up, half the CPU of `tptdg-figure --version`.
target_compile_definitions(tptdg_cli PUBLIC CXXOPTS_NO_REGEX)

add_executable(tptdg_figure main.cpp)
set_target_properties(tptdg_figure PROPERTIES OUTPUT_NAME tptdg-figure RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(tptdg_figure PRIVATE tptdg_cli $<BUILD_INTERFACE:tptdg_warnings>)
install(TARGETS tptdg_figure RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
