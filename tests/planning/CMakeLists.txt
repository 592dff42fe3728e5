# Tests of st_lib/planning (issue 4) that need more than ST asserts: the time-optimal search
# against a brute-force grid search on the full dynamics, feasibility at 10x finer sampling,
# tightness, and (Python) the ratio to the TOPP-RA time-optimal bound.
include(GoogleTest)

add_executable(test_planning test_planning.cpp)
target_link_libraries(test_planning PRIVATE deltaplc_st GTest::gtest_main)
target_compile_options(test_planning PRIVATE -O2)
gtest_discover_tests(test_planning TEST_PREFIX "planning." DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300)

# Issue 12: the B-spline time scaling (FB_SplineTimeScaling) against the goals, every limit checked on a
# 4000-point grid with the independent model of sim/.
add_executable(test_spline test_spline.cpp)
target_link_libraries(test_spline PRIVATE deltaplc_st deltaplc_st_eigen deltaplc_sim GTest::gtest_main)
target_compile_options(test_spline PRIVATE -O2)
gtest_discover_tests(test_spline TEST_PREFIX "planning." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# T / T_bound against TOPP-RA (PyPI toppra, pinned in requirements.txt, the project venv of `make deps`);
# the coefficients come from `deltaplc plan --export-coef`, the bound from tools/deltaplc/toppra_bound.py.
add_test(NAME planning.toppra_bound
         COMMAND ${DELTAPLC_VENV_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_toppra.py $<TARGET_FILE:deltaplc>
                 ${CMAKE_BINARY_DIR}/planning_toppra)
set_tests_properties(planning.toppra_bound PROPERTIES TIMEOUT 900)

find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME planning.cli_plan
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_plan.py $<TARGET_FILE:deltaplc>)
set_tests_properties(planning.cli_plan PROPERTIES TIMEOUT 120)
