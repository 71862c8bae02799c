# tessera_warnings(target): our code builds warning-free with -Wall -Wextra.
# Third-party headers are included as SYSTEM by their imported targets, so their warnings stay out.
function(tessera_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
endfunction()

# tessera_add_test(name LABELS l1 [l2...] SOURCES s1 [s2...] LIBS lib...):
# a GoogleTest executable registered test-by-test with CTest, carrying the given labels.
function(tessera_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "LABELS;SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  tessera_warnings(${name})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    PROPERTIES TIMEOUT ${T_TIMEOUT}
    DISCOVERY_TIMEOUT 60)
  # gtest_discover_tests writes PROPERTIES into its generated script unquoted, so a list of
  # labels would come out as "LABELS a b" (only `a` kept). The labels are set instead by a script
  # CTest includes after the discovered tests (listed in ${name}_TESTS) are defined.
  set(_labels_script "${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake")
  file(WRITE "${_labels_script}"
    "if(${name}_TESTS)\n"
    "  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${T_LABELS}\")\n"
    "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${_labels_script}")
endfunction()
