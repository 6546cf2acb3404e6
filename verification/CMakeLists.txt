# Verification suite: Catch2 v2 tests registered with CTest through one helper.
# Each test links the whole library (reference, kernels, cli) and GSL for exact solutions.
add_library(granrad_test_main STATIC test_main.cpp)
target_link_libraries(granrad_test_main PUBLIC Catch2::Catch2)

# granrad_add_test(<name> <source>... LABELS <kind>...)
# Every test carries one or two CTest labels saying what it checks against, so that
# `ctest -L <kind>` runs one kind:
#   exact        exact solutions (slabs, sphere conduction, lumped sphere, contact series, Hertz,
#                closed-form volumes, quadrature moments)
#   equivalence  the OpenMP kernels against the reference
#   scene        scene and packing input, their validation and derived data
#   cli          the granrad program end to end
#   study        the paper's cases (De Beer) and measured studies
#   unit         the rest (conservation, invariances, components)
set(GRANRAD_TEST_KINDS exact equivalence scene cli study unit)
function(granrad_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LABELS")
  if(NOT arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "granrad_add_test(${name}): no source files")
  endif()
  if(NOT arg_LABELS)
    # Keep the tree configuring, but say so: every test should say what it checks against.
    message(AUTHOR_WARNING "granrad_add_test(${name}): no LABELS given; labelled 'unit'")
    set(arg_LABELS unit)
  endif()
  foreach(label IN LISTS arg_LABELS)
    if(NOT label IN_LIST GRANRAD_TEST_KINDS)
      message(FATAL_ERROR "granrad_add_test(${name}): unknown label '${label}' (kinds: ${GRANRAD_TEST_KINDS})")
    endif()
  endforeach()
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE granrad::cli granrad_test_main GSL::gsl)
  target_compile_definitions(${name} PRIVATE GRANRAD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "${arg_LABELS}")
endfunction()

granrad_add_test(test_mesh mesh/mesh_test.cpp LABELS unit)
granrad_add_test(test_scene scene/scene_test.cpp LABELS scene)
granrad_add_test(test_cli scene/cli_test.cpp LABELS cli)
granrad_add_test(test_quadrature radiation/quadrature_test.cpp LABELS exact)
granrad_add_test(test_energy radiation/energy_test.cpp LABELS unit)
granrad_add_test(test_permutation radiation/permutation_test.cpp LABELS unit)
granrad_add_test(test_slabs cases/slab_test.cpp LABELS exact)
granrad_add_test(test_p1_box cases/p1_box_test.cpp LABELS study)
granrad_add_test(test_analytic_references radiation/analytic_references_test.cpp LABELS exact)
granrad_add_test(test_equivalence equivalence/dom_equivalence_test.cpp LABELS equivalence)
granrad_add_test(test_sphere_box coupling/sphere_box_test.cpp LABELS exact)
granrad_add_test(test_shell particles/shell_test.cpp LABELS exact)
granrad_add_test(test_shell_equivalence equivalence/shell_equivalence_test.cpp LABELS equivalence)
granrad_add_test(test_transient_equivalence equivalence/transient_equivalence_test.cpp LABELS equivalence)
granrad_add_test(test_particle_scene particles/particle_scene_test.cpp LABELS scene)
granrad_add_test(test_transient_cli particles/transient_cli_test.cpp LABELS cli)
granrad_add_test(test_particle_radiation cases/particle_radiation_test.cpp LABELS exact)
granrad_add_test(test_motion particles/motion_test.cpp LABELS unit)
granrad_add_test(test_convection particles/convection_test.cpp LABELS exact)
granrad_add_test(test_wall_profile radiation/wall_profile_test.cpp LABELS scene exact)
granrad_add_test(test_dem packing/dem_test.cpp LABELS exact scene)
granrad_add_test(test_contact contact/contact_test.cpp LABELS exact)
granrad_add_test(test_contact_equivalence equivalence/contact_equivalence_test.cpp LABELS equivalence)
granrad_add_test(test_contact_loop contact/contact_loop_test.cpp LABELS exact study)
granrad_add_test(test_voronoi packing/voronoi_test.cpp LABELS scene exact)
granrad_add_test(test_dem_equivalence equivalence/dem_equivalence_test.cpp LABELS equivalence)
granrad_add_test(test_p1 radiation/p1_test.cpp LABELS exact)
# The gas phase and the AVM: each group of tests in its own list file.
include(gas/flow_tests.cmake)
include(gas/enthalpy_tests.cmake)
include(gas/benchmark_tests.cmake)
include(coupling/avm_tests.cmake)
include(gas/coupled_tests.cmake)
include(radiation/mc_tests.cmake)
include(equivalence/gas_tests.cmake)
include(radiation/boundary_solver_tests.cmake)
include(cli/reliability_tests.cmake)

# Documentation checks (verification/docs/): every reference in the repository's text files
# resolves, and the commands documented in README.md and docs/ still run (against this build).
find_program(GRANRAD_PYTHON3 python3 REQUIRED)
add_test(NAME docs_references
         COMMAND ${GRANRAD_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_refs.py ${CMAKE_SOURCE_DIR})
add_test(NAME docs_commands
         COMMAND ${GRANRAD_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_commands.py
                 --build ${CMAKE_BINARY_DIR} --source ${CMAKE_SOURCE_DIR})
set_tests_properties(docs_references docs_commands PROPERTIES LABELS docs)
set_tests_properties(docs_commands PROPERTIES TIMEOUT 300)
