# Integration tests (issue 3): the compiled ST library against the sim/ reference, the thesis's
# simplified-vs-full table, and the deltaplc command-line tool. Test names start with
# "integration." so `ctest -R integration` selects them.
include(GoogleTest)

add_executable(test_st_vs_sim test_st_vs_sim.cpp)
target_link_libraries(test_st_vs_sim PRIVATE deltaplc_st_eigen deltaplc_sim GTest::gtest_main)
gtest_discover_tests(test_st_vs_sim TEST_PREFIX "integration.st_vs_sim." DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 120)

add_executable(test_simplified_vs_full test_simplified_vs_full.cpp)
target_link_libraries(test_simplified_vs_full PRIVATE deltaplc_st_eigen GTest::gtest_main)
target_compile_definitions(test_simplified_vs_full PRIVATE
                           DELTAPLC_REPORT_DIR="${CMAKE_BINARY_DIR}/reports")
gtest_discover_tests(test_simplified_vs_full TEST_PREFIX "integration.simplified_vs_full."
                     DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)

find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME integration.deltaplc_cli
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.py $<TARGET_FILE:deltaplc>)
set_tests_properties(integration.deltaplc_cli PROPERTIES TIMEOUT 60)
