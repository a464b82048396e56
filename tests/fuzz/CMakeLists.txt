# libFuzzer targets (TPTDG_FUZZ=ON, clang): one per input the tool parses, each with a seed corpus
# in corpus/<name>/ and a dictionary (expression.dict, cli.dict or yaml.dict). `fuzzers` builds
# them all; run one with tests/fuzz/run.sh (CI: .ci/run).
add_custom_target(fuzzers)
function(tptdg_add_fuzzer name)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE TPTDG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  add_dependencies(fuzzers fuzz_${name})
endfunction()

tptdg_add_fuzzer(expression tptdg::solver)
tptdg_add_fuzzer(scenario tptdg::team)
tptdg_add_fuzzer(style tptdg_figures)
tptdg_add_fuzzer(manifest tptdg_figures)
tptdg_add_fuzzer(cli tptdg_cli)
