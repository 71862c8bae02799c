# Fuzz targets (docs/robustness.md, "Sanitizers and fuzzing"): one LLVMFuzzerTestOneInput per
# input format. With TESSERA_FUZZ (clang, `make fuzz`) each is a libFuzzer binary; otherwise it
# links replay_main.cpp, and CTest (label `fuzz`) runs it over its seed corpus and its
# regression inputs (every input that once crashed) and every file of scenes/ (the example
# scenes and their assets, whatever their format: each loader must refuse the others cleanly),
# which takes seconds.
set(_fuzz_targets scene_parser obj gltf image)
set(scene_parser_fuzz_libs tessera::renderer)
set(obj_fuzz_libs tessera::geometry)
set(gltf_fuzz_libs tessera::geometry)
set(image_fuzz_libs tessera::texturing)

add_library(tessera_fuzz_support STATIC fuzz_input_file.cpp)
tessera_warnings(tessera_fuzz_support)
if(NOT TESSERA_FUZZ)
  add_library(tessera_fuzz_replay STATIC replay_main.cpp)
  tessera_warnings(tessera_fuzz_replay)
endif()

foreach(_target IN LISTS _fuzz_targets)
  set(_exe ${_target}_fuzz)
  add_executable(${_exe} ${_exe}.cpp)
  target_link_libraries(${_exe} PRIVATE ${${_exe}_libs} tessera::core tessera_fuzz_support)
  tessera_warnings(${_exe})
  if(TESSERA_FUZZ)
    target_link_options(${_exe} PRIVATE -fsanitize=fuzzer)
    set(_replay_args -runs=0)  # libFuzzer: run the given inputs once, do not fuzz
  else()
    target_link_libraries(${_exe} PRIVATE tessera_fuzz_replay)
    set(_replay_args)
  endif()
  if(TESSERA_BUILD_TESTS)
    add_test(NAME fuzz_replay_${_target}
      COMMAND ${_exe} ${_replay_args} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_target}
              ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${_target} ${CMAKE_SOURCE_DIR}/scenes)
    set_tests_properties(fuzz_replay_${_target} PROPERTIES LABELS fuzz TIMEOUT 120)
  endif()
endforeach()
