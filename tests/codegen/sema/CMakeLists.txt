# Unit tests of stage 3 (semantic analysis) through the front end, one file per part of the checker
# (resolver, expressions, statements, stdlib, config, and the whole-project model in test_sema.cpp).
# Test names are prefixed with "sema.".
include(GoogleTest)

add_executable(test_stc_sema test_resolver.cpp test_expressions.cpp test_statements.cpp test_stdlib.cpp
                             test_config.cpp test_sema.cpp test_portable.cpp)
target_include_directories(test_stc_sema PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_stc_sema PRIVATE stc_frontend GTest::gtest_main)
gtest_discover_tests(test_stc_sema TEST_PREFIX "sema." DISCOVERY_TIMEOUT 60)
