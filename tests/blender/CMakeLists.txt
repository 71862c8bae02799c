# Blender add-on tests (label `blender`): Debian's blender runs the scripts headless with the
# add-on from plugins/blender. Skipped (reported as such by CTest, exit code 77) when blender is
# not installed; $TESSERA_BLENDER at configure time names another binary.
if(DEFINED ENV{TESSERA_BLENDER})
  set(TESSERA_BLENDER_EXECUTABLE "$ENV{TESSERA_BLENDER}" CACHE FILEPATH "Blender for the add-on tests")
else()
  find_program(TESSERA_BLENDER_EXECUTABLE blender)
endif()

# Materials and displacement: node trees -> Tessera JSON, renders compared with Cycles.
if(TESSERA_BLENDER_EXECUTABLE)
  add_test(NAME blender_materials
    COMMAND ${TESSERA_BLENDER_EXECUTABLE} -b --factory-startup --python-exit-code 1
            --python ${CMAKE_CURRENT_SOURCE_DIR}/test_materials.py --
            --tessera $<TARGET_FILE:tessera> --out ${CMAKE_CURRENT_BINARY_DIR}/materials)
else()
  add_test(NAME blender_materials
    COMMAND sh -c "echo 'no blender (Debian package blender): blender_materials skipped'; exit 77")
endif()
set_tests_properties(blender_materials PROPERTIES LABELS blender SKIP_RETURN_CODE 77 TIMEOUT 300)

# The render engine and the scene export (run_blender_test.py runs blender and checks the
# result; it exits 77 itself without blender): passes, resolution, instancing, Combined vs
# `tessera render` of the exported scene bit for bit, cancel; mean colour against Cycles per
# light type; the environment map's orientation and Mapping rotation against Cycles; render
# borders with and without crop (size, placement and outside as Cycles', pixels as the whole
# frame's bit for bit); an animation (per-frame export and images); readable reports for a
# missing binary and for a CLI error.
foreach(_case engine cycles environment border animation missing-binary cli-error)
  add_test(NAME blender_${_case}
    COMMAND /usr/bin/env python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_blender_test.py ${_case}
      $<TARGET_FILE:tessera> ${CMAKE_CURRENT_BINARY_DIR}/${_case})
  set_tests_properties(blender_${_case} PROPERTIES LABELS blender SKIP_RETURN_CODE 77
    TIMEOUT 240 PROCESSORS 2)
endforeach()
