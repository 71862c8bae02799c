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
