# The Debian package (docs/INSTALL.md, "The Debian package"): `cpack -G DEB` in a build folder
# configured with the prefix /usr (tools/make-deb.sh does it all in one command) writes
# springopt_VERSION_ARCH.deb with what `cmake --install` puts under /usr: the CLI, the
# libraries, the headers, the CMake and pkg-config files, the problems and catalogues, the
# Python module in Debian's /usr/lib/python3/dist-packages, and the man page springopt.1.
# Included at the end of the top-level CMakeLists.txt.

# The man page, from the CLI's --help and --version (help2man); without help2man, none
# (tools/install-deps.sh installs it; the package test then fails on the missing page).
find_program(SPRINGOPT_HELP2MAN help2man)
if(SPRINGOPT_HELP2MAN)
  set(_man ${CMAKE_CURRENT_BINARY_DIR}/man/springopt.1)
  add_custom_command(OUTPUT ${_man}.gz
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/man
    COMMAND ${SPRINGOPT_HELP2MAN} --locale=C.UTF-8 --no-info --no-discard-stderr --section=1
            "--name=choose the spring of a cable-driven hybrid joint" --output=${_man} $<TARGET_FILE:springopt>
    COMMAND gzip -9nf ${_man}
    DEPENDS springopt VERBATIM)
  add_custom_target(springopt_man ALL DEPENDS ${_man}.gz)
  install(FILES ${_man}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME springopt)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "springopt developers <springopt@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "chooses the helical compression spring of a cable-driven hybrid joint")
set(CPACK_PACKAGE_DESCRIPTION "springopt computes the wrench-feasible workspace and the joint stiffness index of a cable-driven
hybrid joint for one spring, searches spring catalogues and vendor stock lists, builds Pareto
fronts, selects a design by a declared rule and writes a design-review report. The package holds
the command-line tool, the C++ library and headers with CMake and pkg-config files, the Python
module and the shipped problems and catalogues.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # springopt_VERSION_ARCH.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# Depends: the packages of the shared libraries the CLI and the Python module link
# (dpkg-shlibdeps), and the Python the module was built for (its ABI tag is in the file name).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
if(TARGET springopt_python AND SPRINGOPT_PYTHON_VERSION)  # set by python/CMakeLists.txt
  string(REPLACE "." ";" _pv "${SPRINGOPT_PYTHON_VERSION}")
  list(GET _pv 0 _major)
  list(GET _pv 1 _minor)
  math(EXPR _next "${_minor} + 1")
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3 (>= ${_major}.${_minor}), python3 (<< ${_major}.${_next}), python3-numpy")
endif()
# The report draws with gnuplot (a separate program, not linked); GNU parallel runs shards.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "gnuplot-nox")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "parallel")
include(CPack)

if(SPRINGOPT_BUILD_TESTS AND NOT SPRINGOPT_SANITIZE AND SPRINGOPT_HELP2MAN)
  add_test(NAME Package.DebHoldsEverythingAndEvaluates
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/package/deb.sh ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/deb-test ${PROJECT_VERSION})
  # cpack builds the preinstall target in this build folder, and pip builds the module there:
  # never two builds of one folder at once (with the consumer test's install, which reads it).
  set_tests_properties(Package.DebHoldsEverythingAndEvaluates PROPERTIES TIMEOUT 600 LABELS slow RESOURCE_LOCK build_tree)
endif()
if(SPRINGOPT_BUILD_TESTS AND NOT SPRINGOPT_SANITIZE AND TARGET springopt_python)
  add_test(NAME Package.PipInstallsIntoAVenv
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/package/pip.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/pip-test)
  set_tests_properties(Package.PipInstallsIntoAVenv PROPERTIES TIMEOUT 600 LABELS slow RESOURCE_LOCK build_tree)
endif()
