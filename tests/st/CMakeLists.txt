# The compiler's conformance suite, written in ST: execution cases (`stc test`) and bad inputs whose
# diagnostics must match the EXPECT annotations. Every file is its own ctest.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

file(GLOB exec_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exec/*_test.st)
foreach(f ${exec_tests})
  get_filename_component(n ${f} NAME_WE)
  stc_add_test(st_exec_${n} FILES ${f})
endforeach()

file(GLOB bad_inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bad/*.st)
foreach(f ${bad_inputs})
  get_filename_component(n ${f} NAME_WE)
  add_test(NAME st_bad_${n}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_diagnostics.py $<TARGET_FILE:stc> ${f})
endforeach()

# `stc --portable`: for each check a bad example (its findings, as warnings and with --portable=error as
# errors) and a good one (the portable spelling, no finding).
file(GLOB portable_examples CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/portable/*.st)
foreach(f ${portable_examples})
  get_filename_component(n ${f} NAME_WE)
  add_test(NAME st_portable_${n}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_portable.py $<TARGET_FILE:stc> ${f})
endforeach()
