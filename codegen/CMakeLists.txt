# stc: the Structured Text -> C++17 compiler. One library per stage keeps the layering visible:
# stage1 lexer -> stage2 parser/AST -> stage3 semantic analysis -> stage4 C++ emitter (+ PLCopen XML).
add_subdirectory(support)

add_library(stc_common STATIC src/common/source.cpp src/common/diag.cpp)
target_include_directories(stc_common PUBLIC src)
target_link_libraries(stc_common PUBLIC stc_support)  # header-only: the date-literal parser, UTF-8

add_library(stc_stage1_lexer STATIC src/stage1_lexer/lexer.cpp)
target_link_libraries(stc_stage1_lexer PUBLIC stc_common)

add_library(stc_stage2_parser STATIC src/stage2_parser/parser.cpp src/stage2_parser/printer.cpp)
target_link_libraries(stc_stage2_parser PUBLIC stc_stage1_lexer)

add_library(stc_stage3_sema STATIC src/stage3_sema/types.cpp src/stage3_sema/sema.cpp
  src/stage3_sema/resolver.cpp src/stage3_sema/expressions.cpp src/stage3_sema/statements.cpp
  src/stage3_sema/stdlib.cpp src/stage3_sema/config.cpp src/stage3_sema/portable.cpp)
target_link_libraries(stc_stage3_sema PUBLIC stc_stage2_parser)

add_library(stc_stage4_cpp STATIC src/stage4_cpp/emitter.cpp src/stage4_cpp/app_entry.cpp)
target_link_libraries(stc_stage4_cpp PUBLIC stc_stage3_sema)

add_library(stc_plcopen STATIC src/plcopen/xml_export.cpp)
target_link_libraries(stc_plcopen PUBLIC stc_stage3_sema)
target_compile_definitions(stc_plcopen PRIVATE STC_VERSION="${PROJECT_VERSION}")

add_library(stc_frontend STATIC src/driver/pipeline.cpp)
target_link_libraries(stc_frontend PUBLIC stc_stage3_sema)

add_executable(stc src/driver/main.cpp src/driver/files.cpp src/driver/app_build.cpp src/driver/app_package.cpp)
target_link_libraries(stc PRIVATE stc_frontend stc_stage4_cpp stc_plcopen stc_support ${CMAKE_DL_LIBS})
target_compile_definitions(stc PRIVATE
  STC_VERSION="${PROJECT_VERSION}"
  STC_SUPPORT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/support/include")

if(DELTAPLC_FUZZ)
  add_executable(stc_fuzz fuzz/fuzz_frontend.cpp)
  target_link_libraries(stc_fuzz PRIVATE stc_frontend)
  target_compile_options(stc_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_options(stc_fuzz PRIVATE -fsanitize=fuzzer)
endif()
