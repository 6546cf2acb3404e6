# Verification suite: Catch2 v2 tests registered with CTest through one helper.
# Each test links the whole library (reference, kernels, cli) and GSL for exact solutions.
add_library(granrad_test_main STATIC test_main.cpp)
target_link_libraries(granrad_test_main PUBLIC Catch2::Catch2)

function(granrad_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE granrad::cli granrad_test_main GSL::gsl)
  target_compile_definitions(${name} PRIVATE GRANRAD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
endfunction()

granrad_add_test(test_mesh mesh/mesh_test.cpp)
granrad_add_test(test_scene scene/scene_test.cpp)
granrad_add_test(test_cli scene/cli_test.cpp)
granrad_add_test(test_quadrature radiation/quadrature_test.cpp)
granrad_add_test(test_energy radiation/energy_test.cpp)
granrad_add_test(test_permutation radiation/permutation_test.cpp)
granrad_add_test(test_slabs cases/slab_test.cpp)
granrad_add_test(test_equivalence equivalence/dom_equivalence_test.cpp)
granrad_add_test(test_sphere_box coupling/sphere_box_test.cpp)
granrad_add_test(test_shell particles/shell_test.cpp)
granrad_add_test(test_shell_equivalence equivalence/shell_equivalence_test.cpp)
granrad_add_test(test_transient_equivalence equivalence/transient_equivalence_test.cpp)
