# Google Benchmark executables; not part of `all`: build them with `--target benchmarks`.
find_package(benchmark REQUIRED)
add_custom_target(benchmarks)
function(tptdg_add_benchmark name)
  add_executable(bench_${name} EXCLUDE_FROM_ALL bench_${name}.cpp)
  target_link_libraries(bench_${name} PRIVATE benchmark::benchmark_main ${ARGN} $<BUILD_INTERFACE:tptdg_warnings>)
  add_dependencies(benchmarks bench_${name})
endfunction()
tptdg_add_benchmark(encode tptdg::render)
