# bench/hmi (issue 15): the LCM host interface and the web HMI at 1 kHz status, a Python script run by
# bench/run_all.py like the Google Benchmark executables (an imported executable in the list).
if(DELTAPLC_HAVE_LCM AND TARGET hmi_web)
  add_executable(bench_hmi IMPORTED GLOBAL)
  set_target_properties(bench_hmi PROPERTIES IMPORTED_LOCATION ${CMAKE_CURRENT_SOURCE_DIR}/bench_hmi.py)
  set_property(GLOBAL APPEND PROPERTY DELTAPLC_BENCHMARKS bench_hmi)
endif()
