# Unit tests of the stc support library (codegen/support). Test names are prefixed with
# "support." so that `ctest -R support` selects them.
include(GoogleTest)
find_package(Threads REQUIRED)

# One translation unit per public header, including only that header (twice): checks that
# every header is self-contained and include-guarded.
set(_stc_hdr_srcs "")
foreach(h iec_types iec_runtime iec_arith iec_string iec_convert iec_array iec_std_fb iec_display iec)
  set(_f ${CMAKE_CURRENT_BINARY_DIR}/hdr_${h}.cpp)
  file(CONFIGURE OUTPUT ${_f} CONTENT
       "#include <stc/${h}.hpp>\n#include <stc/${h}.hpp>\nint stc_hdr_${h}_anchor() { return 0; }\n")
  list(APPEND _stc_hdr_srcs ${_f})
endforeach()

# Generated-code-shaped TU that must stay warning-free under -Wall -Wextra (both compilers).
add_library(stc_support_warnings OBJECT warnings_clean.cpp)
target_link_libraries(stc_support_warnings PRIVATE stc_support)
target_compile_options(stc_support_warnings PRIVATE -Wall -Wextra -Werror)

add_executable(test_stc_support
  test_types_runtime.cpp
  test_arith.cpp
  test_convert.cpp
  test_string.cpp
  test_date.cpp
  test_array.cpp
  test_std_fb.cpp
  test_display.cpp
  test_line_directive.cpp
  test_properties.cpp
  ${_stc_hdr_srcs}
  $<TARGET_OBJECTS:stc_support_warnings>)
target_include_directories(test_stc_support PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_stc_support PRIVATE stc_support GTest::gtest_main Threads::Threads)
gtest_discover_tests(test_stc_support TEST_PREFIX "support." DISCOVERY_TIMEOUT 60)
