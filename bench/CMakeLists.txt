# Google Benchmark executables; not part of `all`: build them with `--target benchmarks`.
find_package(benchmark REQUIRED)
add_custom_target(benchmarks)
function(tptdg_add_benchmark name)
  add_executable(bench_${name} EXCLUDE_FROM_ALL bench_${name}.cpp)
  target_link_libraries(bench_${name} PRIVATE benchmark::benchmark_main ${ARGN} $<BUILD_INTERFACE:tptdg_warnings>)
  add_dependencies(benchmarks bench_${name})
endfunction()
tptdg_add_benchmark(solver tptdg::solver)
tptdg_add_benchmark(space tptdg::solver)
tptdg_add_benchmark(grid tptdg::grid)
target_compile_definitions(bench_solver PRIVATE TPTDG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
tptdg_add_benchmark(team tptdg::team)
tptdg_add_benchmark(gl tptdg::render)
tptdg_add_benchmark(render tptdg::render)
tptdg_add_benchmark(encode tptdg_test_pattern)
pkg_check_modules(BENCH_SWSCALE REQUIRED IMPORTED_TARGET libswscale)  # bench_colour: the converter it replaced
tptdg_add_benchmark(colour tptdg_test_pattern PkgConfig::BENCH_SWSCALE)
target_include_directories(bench_colour PRIVATE ${PROJECT_SOURCE_DIR}/renderer)  # yuv420.hpp
tptdg_add_benchmark(figures tptdg_figures)
tptdg_add_benchmark(animate)
target_compile_definitions(bench_animate PRIVATE TPTDG_CLI="$<TARGET_FILE:tptdg_figure>" TPTDG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(bench_animate tptdg_figure)
pkg_check_modules(REPORT_BENCH_CAIRO REQUIRED IMPORTED_TARGET cairo)  # bench_report draws its fixtures with Cairo
tptdg_add_benchmark(report tptdg::report PkgConfig::REPORT_BENCH_CAIRO)
target_include_directories(bench_report PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # tests/report_fixtures.hpp
tptdg_add_benchmark(views3d tptdg_figures)
tptdg_add_benchmark(startup)
add_executable(startup_hello EXCLUDE_FROM_ALL startup_hello.cpp)
target_compile_definitions(bench_startup PRIVATE TPTDG_CLI="$<TARGET_FILE:tptdg_figure>" TPTDG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           TPTDG_HELLO="$<TARGET_FILE:startup_hello>")
add_dependencies(bench_startup tptdg_figure startup_hello)
