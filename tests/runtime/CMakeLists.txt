# Tests of deltaplc-runtime (runtime/). The fixture configuration (fixtures/fixture.st) is compiled
# by runtime/CMakeLists.txt as the library runtime_fixture (the CLI hosts it too).
include(GoogleTest)

add_executable(test_runtime
  test_io.cpp
  test_online.cpp
  test_scheduling.cpp
  test_values.cpp
  test_variables.cpp
  test_watchdog.cpp)
target_link_libraries(test_runtime PRIVATE deltaplc_runtime runtime_fixture GTest::gtest_main)
gtest_discover_tests(test_runtime TEST_PREFIX "runtime." DISCOVERY_TIMEOUT 60)

# Real time and the CLI subprocess: one at a time, so that timing sanity checks do not compete.
add_executable(test_runtime_realtime test_realtime.cpp test_cli.cpp)
target_link_libraries(test_runtime_realtime PRIVATE deltaplc_runtime runtime_fixture GTest::gtest_main)
target_compile_definitions(test_runtime_realtime PRIVATE DELTAPLC_RUNTIME_EXE="$<TARGET_FILE:deltaplc-runtime>")
add_dependencies(test_runtime_realtime deltaplc-runtime)
gtest_discover_tests(test_runtime_realtime TEST_PREFIX "runtime." DISCOVERY_TIMEOUT 60
  PROPERTIES RUN_SERIAL TRUE TIMEOUT 60)

# SINGLE tasks: their own fixture (fixtures/single.st), so the main fixture's task table stays as is.
stc_add_library(runtime_single
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/single.st
  NAMESPACE runtime_single)
add_executable(test_runtime_single test_single.cpp)
target_link_libraries(test_runtime_single PRIVATE deltaplc_runtime runtime_single GTest::gtest_main)
gtest_discover_tests(test_runtime_single TEST_PREFIX "runtime." DISCOVERY_TIMEOUT 60
  PROPERTIES RUN_SERIAL TRUE TIMEOUT 60)

# The CLI's output paths (issue 14): a closed pipe, a full disk, the status line on a terminal (pty).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME runtime.cli_output
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_output.py $<TARGET_FILE:deltaplc-runtime>)
set_tests_properties(runtime.cli_output PROPERTIES TIMEOUT 60)

# DATE, TOD, DT and WSTRING online and retained: the loader test's program (tests/loader/vartypes.st), linked.
stc_add_library(runtime_vartypes
  SOURCES ${PROJECT_SOURCE_DIR}/tests/loader/vartypes.st
  NAMESPACE runtime_vartypes)
add_executable(test_runtime_vartypes test_vartypes.cpp)
target_link_libraries(test_runtime_vartypes PRIVATE deltaplc_runtime deltaplc_runtime_loader runtime_vartypes GTest::gtest_main)
gtest_discover_tests(test_runtime_vartypes TEST_PREFIX "runtime." DISCOVERY_TIMEOUT 60)
