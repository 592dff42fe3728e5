# tests/reliability (issue 14): the PLCopen property tests, the soak and the fault campaign — the
# runtime library hosting plc/ (DeltaApplication, as deltaplc-runtime does) on the simulated robot.
# `make reliability` runs the full campaign (1 h simulated soak); ctest runs a short one.
include(GoogleTest)

add_executable(test_reliability_blocks test_plcopen_blocks.cpp campaign.cpp)
target_include_directories(test_reliability_blocks PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_reliability_blocks PRIVATE deltaplc_runtime_cli deltaplc_plc GTest::gtest_main)
gtest_discover_tests(test_reliability_blocks TEST_PREFIX "reliability." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)

# The campaign program: `make reliability` runs it with the full 1 h soak and 1 h fault campaign.
add_executable(deltaplc-reliability main.cpp campaign.cpp)
target_include_directories(deltaplc-reliability PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(deltaplc-reliability PRIVATE deltaplc_runtime_cli deltaplc_plc)

# The short campaign in ctest: every fault kind at least once, all invariants asserted (exit status).
add_test(NAME reliability.campaign_short
         COMMAND deltaplc-reliability --soak 60s --faults 400s --seed 14 --property-seeds 20
                 --out ${CMAKE_CURRENT_BINARY_DIR}/short)
set_tests_properties(reliability.campaign_short PROPERTIES TIMEOUT 90)
