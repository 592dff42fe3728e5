# Control tests (issue 5): the compiled ST controllers (deltaplc_st: FB_ComputedTorque,
# FB_DeltaCascade3) in closed loop with the sim/ reference plant, and the cascade tuning procedure.
# Test names start with "control." so `ctest -R control` selects them.
include(GoogleTest)

add_executable(test_control test_closed_loop.cpp test_cascade_tuning.cpp)
target_link_libraries(test_control PRIVATE deltaplc_st_eigen deltaplc_sim GTest::gtest_main)
gtest_discover_tests(test_control TEST_PREFIX "control." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
