# tests/reliability (issue 14): the PLCopen property tests, the soak and the fault campaign — the
# runtime library hosting plc/ (DeltaApplication, as deltaplc-runtime does) on the simulated robot.
# `make reliability` runs the full campaign (1 h simulated soak); ctest runs a short one.
include(GoogleTest)

add_executable(test_reliability_blocks test_plcopen_blocks.cpp)
target_include_directories(test_reliability_blocks PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_reliability_blocks PRIVATE deltaplc_runtime_cli deltaplc_plc GTest::gtest_main)
gtest_discover_tests(test_reliability_blocks TEST_PREFIX "reliability." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)
