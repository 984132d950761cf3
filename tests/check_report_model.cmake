# Layers.ReportRunsNoModel (docs/ARCHITECTURE.md, "The report"; issue 9: the report never
# re-runs the model): the report's library, springopt_report, refers to no function that
# runs the model. Its undefined symbols (nm) are what it calls in springopt_lib; none may be
# an entry point of the spring, joint or workspace model, the design maps, the checks or
# the search. What it draws of a design's poses comes in a DesignFigureData, computed by
# the caller (design_maps); its data sheets are datasheet()'s closed forms, as the results
# writer computes them.
# Run by ctest: cmake -DNM=<nm> -DLIB=<libspringopt_report.a> -P tests/check_report_model.cmake
execute_process(COMMAND ${NM} -C --undefined-only ${LIB} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NM} failed on ${LIB}: ${err}")
endif()
# Not vacuous: the report does call the library (the verdict, the atomic file writer).
# A function's name, then an ABI tag if it returns a std::string, then its parameters.
set(tail "(\\[abi:[a-z0-9]+\\])?\\(")
foreach(used verdict write_file_atomically)
  if(NOT out MATCHES "springopt::${used}${tail}")
    message(FATAL_ERROR "no undefined symbol springopt::${used} in ${LIB}: nm's output was not read as expected")
  endif()
endforeach()
set(model make_spring evaluate_design evaluate_designs evaluate_pose kinematics analyse_workspace workspace_map classify
    feasible_intervals workspace_stats compliance_parts compliance_parts_quadrature spring_displacement coil_load
    homogenised_index design_maps spring_checks max_wire_stress tolerance_intervals run_search run_study
    make_results report_reference rank_and_select)
set(found "")
foreach(f ${model})
  string(REGEX MATCH "springopt::${f}${tail}[^\n]*" hit "${out}")
  if(hit)
    string(APPEND found "  ${hit}\n")
  endif()
endforeach()
if(found)
  message(FATAL_ERROR "springopt_report calls the model (pass what it needs in a DesignFigureData or the Results instead):\n${found}")
endif()
list(LENGTH model n)
message(STATUS "springopt_report refers to none of the ${n} entry points of the model")
