# Benchmarks: programs that print CSV rows (case, backend, threads, resolution, seconds, error,
# git); built with the project, run by hand (docs/performance.md), never by ctest.
function(granrad_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE granrad::cli)
  target_compile_definitions(${name} PRIVATE GRANRAD_GIT="${GRANRAD_GIT}" GRANRAD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endfunction()

granrad_add_benchmark(dom_sweep_bench dom_sweep_bench.cpp)
granrad_add_benchmark(dom_study dom_study.cpp)
target_link_libraries(dom_study PRIVATE GSL::gsl)
granrad_add_benchmark(shell_bench shell_bench.cpp)
granrad_add_benchmark(particle_study particle_study.cpp)
target_link_libraries(particle_study PRIVATE GSL::gsl)
granrad_add_benchmark(contact_bench contact_bench.cpp)
granrad_add_benchmark(neighbour_bench neighbour_bench.cpp)
granrad_add_benchmark(dem_bench dem_bench.cpp)
