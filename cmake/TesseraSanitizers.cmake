# Compiler flags of the sanitizer (TESSERA_SANITIZE) and libFuzzer (TESSERA_FUZZ) builds, applied
# to every target of the project. Suppressions of third-party findings: scripts/sanitizers/.
# GCC's -fsanitize=undefined leaves out float-cast-overflow (a float -> int cast of a value out
# of the int's range), a check input parsing needs, so it is named explicitly (clang has it in
# `undefined` already).
set(_tessera_sanitize_checks -fsanitize=address,undefined,float-cast-overflow)
set(_tessera_sanitizers ${_tessera_sanitize_checks} -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
if(TESSERA_SANITIZE AND TESSERA_FUZZ)
  message(FATAL_ERROR "TESSERA_FUZZ already includes the sanitizers; set only one of the two")
endif()
if(TESSERA_SANITIZE)
  add_compile_options(${_tessera_sanitizers})
  add_link_options(${_tessera_sanitize_checks})
endif()
if(TESSERA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TESSERA_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
  endif()
  # fuzzer-no-link: coverage instrumentation without libFuzzer's main, which only the fuzz
  # targets link (-fsanitize=fuzzer, fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link ${_tessera_sanitizers})
  add_link_options(${_tessera_sanitize_checks})
endif()
