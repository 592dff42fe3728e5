# Tests of the chapter-5 experiments (experiments/): assertions are ratios between conditions of the
# same run (CTC vs cascade, rectangle vs ellipse, optimised vs default) and the command line.
# Test names start with "experiments.".
include(GoogleTest)

add_executable(test_experiments test_studies.cpp test_cli.cpp)
target_link_libraries(test_experiments PRIVATE deltaplc_experiments GTest::gtest_main)
target_compile_definitions(test_experiments PRIVATE
  DELTAPLC_EXPERIMENTS_EXE="$<TARGET_FILE:deltaplc-experiments>"
  DELTAPLC_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(test_experiments deltaplc-experiments)
gtest_discover_tests(test_experiments TEST_PREFIX "experiments." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
