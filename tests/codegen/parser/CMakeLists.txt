# Unit tests of stage 2 (parser and printer) and the parse -> print -> parse round trip over every .st
# file of the repository. Test names are prefixed with "parser.".
include(GoogleTest)

# The round-trip corpus, globbed at configure time; CONFIGURE_DEPENDS re-runs the glob on every build, and
# file(CONFIGURE) rewrites the list only when it changed (so the test is rebuilt, and rediscovered, then).
file(GLOB_RECURSE _stc_roundtrip_files CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/tests/st/*.st
  ${PROJECT_SOURCE_DIR}/tests/st_lib/*.st
  ${PROJECT_SOURCE_DIR}/st_lib/*.st
  ${PROJECT_SOURCE_DIR}/plc/*.st)
list(FILTER _stc_roundtrip_files EXCLUDE REGEX "/tests/st/bad/(lex|syn)_[^/]*\\.st$")
list(SORT _stc_roundtrip_files)
set(_stc_roundtrip_list "")
foreach(f ${_stc_roundtrip_files})
  string(APPEND _stc_roundtrip_list "    \"${f}\",\n")
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/roundtrip_files.inc CONTENT "${_stc_roundtrip_list}")

add_executable(test_stc_parser test_parser.cpp test_roundtrip.cpp test_fmt_comments.cpp)
target_include_directories(test_stc_parser PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(test_stc_parser PRIVATE DELTAPLC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(test_stc_parser PRIVATE stc_stage2_parser GTest::gtest_main)
gtest_discover_tests(test_stc_parser TEST_PREFIX "parser." DISCOVERY_TIMEOUT 60)
