# Fuzz harnesses (docs/TESTING.md, "Hostile input"). Each harness is built twice:
#  - with SPRINGOPT_FUZZ=ON (clang): fuzz_NAME, a libFuzzer binary with ASan+UBSan;
#  - with the tests: fuzz_regress_NAME, the same harness over its seed corpus and every
#    input a fuzzer found (regressions/NAME/), run by ctest as FuzzRegression.NAME.
set(src ${PROJECT_SOURCE_DIR})
set(fuzz_seeds_problem ${src}/problems)
set(fuzz_seeds_stock ${src}/catalogs/example-stock.csv)
set(fuzz_seeds_design ${CMAKE_CURRENT_SOURCE_DIR}/seeds/design)
set(fuzz_seeds_results ${src}/results ${CMAKE_CURRENT_SOURCE_DIR}/seeds/results)
foreach(h problem stock design results)
  if(SPRINGOPT_FUZZ)
    add_executable(fuzz_${h} fuzz_${h}.cpp)
    target_link_libraries(fuzz_${h} PRIVATE springopt_lib)
    target_compile_definitions(fuzz_${h} PRIVATE SPRINGOPT_SOURCE_DIR="${src}")
    target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
  endif()
  if(SPRINGOPT_BUILD_TESTS AND NOT SPRINGOPT_FUZZ)
    add_executable(fuzz_regress_${h} fuzz_${h}.cpp regression_main.cpp)
    target_link_libraries(fuzz_regress_${h} PRIVATE springopt_lib)
    target_compile_definitions(fuzz_regress_${h} PRIVATE SPRINGOPT_SOURCE_DIR="${src}")
    add_test(NAME FuzzRegression.${h}
             COMMAND fuzz_regress_${h} ${fuzz_seeds_${h}} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${h})
  endif()
endforeach()
