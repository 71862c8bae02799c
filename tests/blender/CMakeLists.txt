# Tests of the Blender add-on (plugins/blender, docs/blender.md): Debian's blender runs each
# script of this directory headless with the add-on enabled from the repository. Skipped
# (exit 77, reported as such by CTest) when blender is not installed.
foreach(_case engine cycles missing-binary cli-error)
  add_test(NAME blender_${_case}
    COMMAND /usr/bin/env python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_blender_test.py ${_case}
      $<TARGET_FILE:tessera> ${CMAKE_CURRENT_BINARY_DIR}/${_case})
  set_tests_properties(blender_${_case} PROPERTIES LABELS blender SKIP_RETURN_CODE 77
    TIMEOUT 240 PROCESSORS 2)
endforeach()
