# heartloop render RUN_DIR with the run's settings must draw the run's frames
# again, byte for byte: every images/NAME_NNNN.png against rendered/.
#   cmake -DHEARTLOOP=<exe> -DRUN=<run folder> -P same_frames.cmake
file(REMOVE_RECURSE "${RUN}/rendered")
execute_process(COMMAND "${HEARTLOOP}" render "${RUN}" RESULT_VARIABLE code
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "heartloop render failed (${code}): ${err}")
endif()
file(GLOB frames RELATIVE "${RUN}/images" "${RUN}/images/*.png")
list(LENGTH frames n)
if(n LESS 16)
  message(FATAL_ERROR "expected the frames of at least two outputs in ${RUN}/images, found ${n}")
endif()
foreach(frame ${frames})
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files
                          "${RUN}/images/${frame}" "${RUN}/rendered/${frame}"
                  RESULT_VARIABLE differ)
  if(differ)
    message(FATAL_ERROR "${frame}: the re-rendered frame differs from the run's")
  endif()
endforeach()
message("${n} frames re-rendered byte for byte")
