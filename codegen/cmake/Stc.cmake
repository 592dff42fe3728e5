# stc_add_library(<name> SOURCES a.st b.st ... [NAMESPACE ns] [PORTABLE])
# Compiles the ST sources with stc into <build>/stc/<name>/<name>.hpp/.cpp whenever a source changes,
# and makes a library target <name> that links the IEC support library. Compile errors point at the
# .st files (stc's diagnostics; #line directives for errors in the generated C++).
# PORTABLE: compile with `--portable=error`, so that any construct the 2nd edition, matiec or STruC++
# does not accept fails the build (codegen/README.md lists the checks).
function(stc_add_library name)
  cmake_parse_arguments(ARG "PORTABLE" "NAMESPACE" "SOURCES" ${ARGN})
  if(NOT ARG_NAMESPACE)
    set(ARG_NAMESPACE ${name})
  endif()
  set(portable_flag "")
  if(ARG_PORTABLE)
    set(portable_flag --portable=error)
  endif()
  set(out_dir ${CMAKE_BINARY_DIR}/stc/${name})
  set(abs_sources "")
  foreach(src ${ARG_SOURCES})
    get_filename_component(abs ${src} ABSOLUTE)
    list(APPEND abs_sources ${abs})
  endforeach()
  add_custom_command(
    OUTPUT ${out_dir}/${name}.hpp ${out_dir}/${name}.cpp
    COMMAND $<TARGET_FILE:stc> ${abs_sources} -o ${out_dir} --name ${name} --namespace ${ARG_NAMESPACE}
            ${portable_flag}
    DEPENDS stc ${abs_sources}
    COMMENT "stc: compiling Structured Text for ${name}"
    VERBATIM)
  add_library(${name} STATIC ${out_dir}/${name}.cpp)
  # An ST loop that never ends must run until the watchdog stops it, not be removed under C++'s
  # forward-progress rule (clang removes side-effect-free infinite loops).
  target_compile_options(${name} PRIVATE -fno-finite-loops)
  target_include_directories(${name} PUBLIC ${out_dir})
  target_link_libraries(${name} PUBLIC stc_support)
endfunction()

# stc_add_test(<name> FILES a.st test_a.st ...): registers `stc test FILES` with ctest.
function(stc_add_test name)
  cmake_parse_arguments(ARG "" "" "FILES" ${ARGN})
  set(abs_files "")
  foreach(src ${ARG_FILES})
    get_filename_component(abs ${src} ABSOLUTE)
    list(APPEND abs_files ${abs})
  endforeach()
  add_test(NAME ${name} COMMAND $<TARGET_FILE:stc> test ${abs_files})
  set_tests_properties(${name} PROPERTIES TIMEOUT 300)
endfunction()
