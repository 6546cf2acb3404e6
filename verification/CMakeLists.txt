# Verification suite: Catch2 v2 tests registered with CTest, one helper to add a test.
add_library(granrad_test_main STATIC test_main.cpp)
target_link_libraries(granrad_test_main PUBLIC Catch2::Catch2)

function(granrad_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE granrad::cli granrad_test_main GSL::gsl)
  target_compile_definitions(${name} PRIVATE GRANRAD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
endfunction()

granrad_add_test(test_smoke smoke_test.cpp)
