# Every benchmark is a Google Benchmark executable registered with deltaplc_add_benchmark();
# `make bench` runs them all (bench/run_all.py) and merges their JSON into build/bench/results.json.
set_property(GLOBAL PROPERTY DELTAPLC_BENCHMARKS "")
function(deltaplc_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE benchmark::benchmark)
  set_property(GLOBAL APPEND PROPERTY DELTAPLC_BENCHMARKS ${name})
endfunction()

foreach(area codegen sim st_lib plc runtime st_lib_control st_lib_planning closed_loop mujoco hmi canopen)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

get_property(_benches GLOBAL PROPERTY DELTAPLC_BENCHMARKS)
set(_list "")
foreach(b ${_benches})
  list(APPEND _list "$<TARGET_FILE:${b}>")
endforeach()
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/bench/benchmarks.txt CONTENT "$<JOIN:${_list},\n>\n")

# run_all.py's verdicts and exit status (stand-in benchmarks; runs in ctest, not in `make bench`).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME bench.run_all_exit_status COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_run_all.py)
set_tests_properties(bench.run_all_exit_status PROPERTIES TIMEOUT 60)
