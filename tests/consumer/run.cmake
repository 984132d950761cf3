# The consumer test (ctest Install.ConsumerBuildsAgainstTheInstalledTree): installs the build
# tree into a temporary prefix, then configures, builds and runs tests/consumer against it,
# once through find_package(springopt) and once through pkg-config (springopt.pc).
# cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK=... -DVERSION=... -DCXX=... -P run.cmake
foreach(v BUILD_DIR SOURCE_DIR WORK VERSION CXX)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run.cmake: -D${v}=... is required")
  endif()
endforeach()

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "${what}: ok")
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

set(prefix ${WORK}/prefix)
file(REMOVE_RECURSE ${WORK})
run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(f include/springopt/evaluate.hpp include/springopt/version.hpp bin/springopt share/springopt/problems/zhang2020.json)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "the installed tree has no ${f}")
  endif()
endforeach()
run("installed CLI --version" ${prefix}/bin/springopt --version)
if(NOT last_output STREQUAL "${VERSION}\n")
  message(FATAL_ERROR "installed springopt --version says '${last_output}', the build is ${VERSION}")
endif()

set(problem ${prefix}/share/springopt/problems/zhang2020.json)
run("configure the consumer" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${WORK}/build
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DSPRINGOPT_VERSION_WANTED=${VERSION})
run("build the consumer" ${CMAKE_COMMAND} --build ${WORK}/build)
run("run the consumer" ${WORK}/build/consumer ${problem})
message(STATUS "${last_output}")

find_program(PKG_CONFIG NAMES pkg-config pkgconf)
if(NOT PKG_CONFIG)
  message(STATUS "no pkg-config on this machine: springopt.pc not exercised")
  return()
endif()
file(GLOB pcdir ${prefix}/lib*/pkgconfig ${prefix}/lib/*/pkgconfig)
set(ENV{PKG_CONFIG_PATH} "${pcdir}")
run("pkg-config --modversion" ${PKG_CONFIG} --modversion springopt)
if(NOT last_output STREQUAL "${VERSION}\n")
  message(FATAL_ERROR "springopt.pc says version '${last_output}', the build is ${VERSION}")
endif()
run("pkg-config --cflags --libs" ${PKG_CONFIG} --cflags --libs springopt)
string(STRIP "${last_output}" flags)
separate_arguments(flags UNIX_COMMAND "${flags}")
run("compile the consumer with springopt.pc" ${CXX} -std=c++17 -O1 ${SOURCE_DIR}/tests/consumer/main.cpp ${flags}
    -o ${WORK}/consumer-pc)
run("run the pkg-config consumer" ${WORK}/consumer-pc ${problem})
