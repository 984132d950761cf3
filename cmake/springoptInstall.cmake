# Installation (docs/INSTALL.md): `cmake --install build --prefix P` puts the public headers,
# the library, the report's library, the CLI, springoptConfig.cmake (+ version file, exported
# targets springopt::springopt and springopt::report), springopt.pc and the shipped problems and catalogues under P.
# Included at the end of the top-level CMakeLists.txt, after every target is defined.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# springopt/version.hpp from project(VERSION).
set(SPRINGOPT_GENERATED_INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/generated/include)
configure_file(${CMAKE_CURRENT_LIST_DIR}/version.hpp.in ${SPRINGOPT_GENERATED_INCLUDE}/springopt/version.hpp @ONLY)
target_include_directories(springopt_lib PUBLIC
  $<BUILD_INTERFACE:${SPRINGOPT_GENERATED_INCLUDE}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

set_target_properties(springopt_lib PROPERTIES EXPORT_NAME springopt)
set_target_properties(springopt_report PROPERTIES EXPORT_NAME report)
set_target_properties(springopt PROPERTIES EXPORT_NAME cli)
install(TARGETS springopt_lib springopt_report EXPORT springoptTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS springopt EXPORT springoptTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/springopt ${SPRINGOPT_GENERATED_INCLUDE}/springopt
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
# The shipped problems with the catalogues they name (the same relative layout).
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/problems ${CMAKE_CURRENT_SOURCE_DIR}/catalogs
        DESTINATION ${CMAKE_INSTALL_DATADIR}/springopt)

# What a consumer must find: one entry per imported target the library links, the package
# that defines it (find_dependency arguments) and its pkg-config module ("" = none; then the
# -l flag). A static library carries its private dependencies into the link too.
set(_springopt_dep_table
  "Eigen3::Eigen|Eigen3 3.3 NO_MODULE|eigen3|"
  "nlohmann_json::nlohmann_json|nlohmann_json 3.10|nlohmann_json|"
  "GSL::gsl|GSL|gsl|"
  "Threads::Threads|Threads||-pthread"
  "NLopt::nlopt|NLopt|nlopt|"
  "Pagmo::pagmo|Pagmo||-lpagmo -lboost_serialization"
  "fmt::fmt|fmt|fmt|"
  "fmt::fmt-header-only|fmt|fmt|"
  "TBB::tbb|TBB|tbb|")
# The report's library (springopt_report) links springopt_lib and what it names here too.
get_target_property(_springopt_links springopt_lib LINK_LIBRARIES)
get_target_property(_springopt_report_links springopt_report LINK_LIBRARIES)
list(APPEND _springopt_links ${_springopt_report_links})
list(REMOVE_DUPLICATES _springopt_links)
list(REMOVE_ITEM _springopt_links springopt_lib)
get_target_property(_springopt_iface springopt_lib INTERFACE_LINK_LIBRARIES)
get_target_property(_springopt_type springopt_lib TYPE)
set(SPRINGOPT_CONFIG_DEPENDENCIES "")
set(SPRINGOPT_PC_REQUIRES "")
set(SPRINGOPT_PC_REQUIRES_PRIVATE "")
set(SPRINGOPT_PC_LIBS "")
set(SPRINGOPT_PC_LIBS_PRIVATE "")
foreach(_lib IN LISTS _springopt_links)
  if(NOT TARGET ${_lib})
    continue()
  endif()
  set(_known FALSE)
  foreach(_row IN LISTS _springopt_dep_table)
    string(REPLACE "|" ";" _row "${_row}")
    list(GET _row 0 _target)
    if(NOT _target STREQUAL _lib)
      continue()
    endif()
    set(_known TRUE)
    list(GET _row 1 _pkg)
    list(GET _row 2 _pc)
    list(GET _row 3 _flags)
    string(APPEND SPRINGOPT_CONFIG_DEPENDENCIES "find_dependency(${_pkg})\n")
    # Public (in the interface) or a static library: consumers need it; else only private.
    if(_lib IN_LIST _springopt_iface OR _springopt_type STREQUAL "STATIC_LIBRARY")
      set(_sfx "")
    else()
      set(_sfx "_PRIVATE")
    endif()
    if(_pc)
      string(APPEND SPRINGOPT_PC_REQUIRES${_sfx} " ${_pc}")
    else()
      string(APPEND SPRINGOPT_PC_LIBS${_sfx} " ${_flags}")
    endif()
  endforeach()
  if(NOT _known)
    message(FATAL_ERROR "cmake/springoptInstall.cmake: springopt_lib or springopt_report links ${_lib}; add its package to _springopt_dep_table")
  endif()
endforeach()

install(EXPORT springoptTargets NAMESPACE springopt:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/springopt)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/springoptConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/springoptConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/springopt)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/springoptConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/springoptConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/springoptConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/springopt)

foreach(v SPRINGOPT_PC_REQUIRES SPRINGOPT_PC_REQUIRES_PRIVATE SPRINGOPT_PC_LIBS SPRINGOPT_PC_LIBS_PRIVATE)
  string(STRIP "${${v}}" ${v})
endforeach()
# springopt.pc, relocatable: prefix is found from the file's own folder (${pcfiledir}).
file(RELATIVE_PATH SPRINGOPT_PC_TO_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
string(REGEX REPLACE "/$" "" SPRINGOPT_PC_TO_PREFIX "${SPRINGOPT_PC_TO_PREFIX}")
configure_file(${CMAKE_CURRENT_LIST_DIR}/springopt.pc.in ${CMAKE_CURRENT_BINARY_DIR}/springopt.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/springopt.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# Not in a sanitized build: its library needs the sanitizer runtime, which a consumer does
# not link (the install itself is the same).
if(SPRINGOPT_BUILD_TESTS AND NOT SPRINGOPT_SANITIZE)
  # A ~20-line consumer project configured, built and run against a tree installed into
  # build/consumer-test/prefix (tests/consumer/run.cmake).
  add_test(NAME Install.ConsumerBuildsAgainstTheInstalledTree
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                   -DWORK=${CMAKE_BINARY_DIR}/consumer-test -DVERSION=${PROJECT_VERSION}
                   -DCXX=${CMAKE_CXX_COMPILER} -P ${CMAKE_SOURCE_DIR}/tests/consumer/run.cmake)
  set_tests_properties(Install.ConsumerBuildsAgainstTheInstalledTree PROPERTIES TIMEOUT 300 LABELS slow RESOURCE_LOCK build_tree)
endif()
