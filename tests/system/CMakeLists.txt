# System tests (issue 6): runtime + plc/ (C_DeltaPlc) + the simulated robot, on the simulated
# clock. Test names start with "system." (`ctest -R '^system\.'`).
include(GoogleTest)

add_executable(test_system test_system.cpp test_manual.cpp)
target_include_directories(test_system PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_system PRIVATE deltaplc_runtime_cli deltaplc_plc GTest::gtest_main)
gtest_discover_tests(test_system TEST_PREFIX "system." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# The headless JSON run of deltaplc-runtime (the default application, delta).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME system.cli_headless
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_headless.py $<TARGET_FILE:deltaplc-runtime>)
set_tests_properties(system.cli_headless PROPERTIES TIMEOUT 60)

# `make run` (scripts/demo.sh) against this build: paced run with status lines, stopped by DEMO_SECONDS
# and by SIGINT (Ctrl-C), both ending in the controlled stop and the summary.
add_test(NAME system.make_run_demo
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_demo.py ${PROJECT_SOURCE_DIR}/scripts/demo.sh
                 ${CMAKE_BINARY_DIR})
set_tests_properties(system.make_run_demo PROPERTIES TIMEOUT 90)

# A checkout without ../shared: the PLCopen schema tests fail with the reason, never vanish (issue 14).
add_test(NAME system.schema_tests_required
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_schema_tests_required.py ${PROJECT_SOURCE_DIR})
set_tests_properties(system.schema_tests_required PROPERTIES TIMEOUT 300)
