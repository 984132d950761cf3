# Layers.UpwardIncludeFails: tests/check_layers.cmake, run on the small tree
# tests/layers_fixture/ (a physics header that includes a study header, and a file in no
# layer), must fail and name both faults; on a tree that breaks no rule it would pass, so a
# checker that no longer looks at the order (or at unmapped files) fails this test.
# Run by ctest: cmake -DSRC=<source dir> -P tests/check_layers_fixture.cmake
execute_process(COMMAND ${CMAKE_COMMAND} -DSRC=${SRC}/tests/layers_fixture -DORDER_ONLY=ON
                        -P ${SRC}/tests/check_layers.cmake
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "the layer check passed a tree with an upward include:\n${out}${err}")
endif()
foreach(want "include/springopt/low.hpp \\(physics\\) includes springopt/high.hpp \\(study\\)"
             "files in no layer" "src/stray.cpp")
  if(NOT err MATCHES "${want}")
    message(FATAL_ERROR "the layer check's message lacks \"${want}\":\n${err}")
  endif()
endforeach()
if(err MATCHES "src/high.cpp")
  message(FATAL_ERROR "the layer check refused an include downward (src/high.cpp includes physics):\n${err}")
endif()
message(STATUS "the layer check fails on the fixture's upward include and unmapped file, as it must")
