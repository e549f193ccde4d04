# SPDX-License-Identifier: MIT
# cmake -DPROGRAM=… -DARGS=a;b -DOUT=file [-DGZIP=ON] -P run_to_file.cmake: runs PROGRAM ARGS and
# writes its standard output to OUT (gzip -9n when GZIP), failing the build when it fails. The
# man page and the completion are made this way from the built rotviz-draw.
set(ENV{ASAN_OPTIONS} detect_leaks=0)  # sanitizer builds: a generator run is no leak test
execute_process(COMMAND ${PROGRAM} ${ARGS} OUTPUT_FILE ${OUT}.tmp RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  file(REMOVE ${OUT}.tmp)
  message(FATAL_ERROR "${PROGRAM} ${ARGS} failed (${rc})")
endif()
if(GZIP)
  execute_process(COMMAND gzip -9n -c ${OUT}.tmp OUTPUT_FILE ${OUT} RESULT_VARIABLE rc)
  file(REMOVE ${OUT}.tmp)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "gzip failed (${rc})")
  endif()
else()
  file(RENAME ${OUT}.tmp ${OUT})
endif()
