# The `package` test: install tessera_texturing into a temporary prefix, configure and build a
# tiny outside project (examples/embed.cpp) against it with find_package, and run it.
# Inputs: BUILD_DIR, CONSUMER_DIR, EMBED_SOURCE, WORK_DIR, BUILD_TYPE, LINKER_FLAGS (the
# sanitizer flags when the library was built with them, so the outside program links), IMAGE
# (an image the program loads) and INSTALL_LIBDIR.
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "${what}: ok")
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

run_step("install" ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/install"
         --component tessera_texturing)
if(NOT EXISTS "${WORK_DIR}/install/include/tessera/texturing/texture.h")
  message(FATAL_ERROR "public header not installed")
endif()
run_step("configure" ${CMAKE_COMMAND} -S "${CONSUMER_DIR}" -B "${WORK_DIR}/build"
         -DCMAKE_BUILD_TYPE=${BUILD_TYPE} "-DCMAKE_PREFIX_PATH=${WORK_DIR}/install"
         "-DEMBED_SOURCE=${EMBED_SOURCE}" "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}")
run_step("build" ${CMAKE_COMMAND} --build "${WORK_DIR}/build")
run_step("run" "${WORK_DIR}/build/embed")
if(NOT step_output MATCHES "ewa-weightmap-1d")
  message(FATAL_ERROR "embed printed no filter results:\n${step_output}")
endif()
message(STATUS "${step_output}")
# An image file: read through the installed OpenImageIO module, found from the installed
# library's directory (the package's RUNPATH entry), not from the build tree.
if(NOT EXISTS "${WORK_DIR}/install/${INSTALL_LIBDIR}/libtessera_oiio.so")
  message(FATAL_ERROR "OpenImageIO module not installed")
endif()
run_step("run with an image" ${CMAKE_COMMAND} -E env --unset=TESSERA_OIIO_MODULE
         "${WORK_DIR}/build/embed" "${IMAGE}")
if(NOT step_output MATCHES "texture 256x256")
  message(FATAL_ERROR "embed did not load ${IMAGE}:\n${step_output}")
endif()
file(REMOVE_RECURSE "${WORK_DIR}")
