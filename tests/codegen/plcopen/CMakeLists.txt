# PLCopen TC6 XML export (`stc --plcopen-xml`). For each project (the fixture in fixtures/ and, when
# it has .st files, st_lib/):
#   plcopen_<p>_export     writes <p>.xml                                   (ctest fixture setup)
#   plcopen_<p>_schema     xmllint --schema tc6_xml_v201.xsd on it
#   plcopen_<p>_roundtrip  check_plcopen.py: declarations vs. an independent scan of the sources,
#                          `stc --check` of the ST rebuilt from the XML, `stc --fmt` equality
# plus plcopen_escaping (XML-hostile text). The schema (tc6_xml_v201.xsd) lives in ../shared beside
# the checkout (DELTAPLC_SHARED_DIR), as on CI; without it (or xmllint) the schema tests FAIL with the
# reason — they never vanish silently (issue 14).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(XMLLINT_EXECUTABLE xmllint)

set(DELTAPLC_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared CACHE PATH "the shared/ folder beside the checkout (PLCopen schema)")
set(PLCOPEN_SCHEMA ${DELTAPLC_SHARED_DIR}/schemas/tc6_xml_v201.xsd)
set(PLCOPEN_CHECKER ${CMAKE_CURRENT_SOURCE_DIR}/check_plcopen.py)
if(XMLLINT_EXECUTABLE AND EXISTS ${PLCOPEN_SCHEMA})
  set(plcopen_schema_ok TRUE)
else()
  set(plcopen_schema_ok FALSE)
  set(plcopen_schema_missing "cannot validate against the PLCopen schema: xmllint '${XMLLINT_EXECUTABLE}', schema ${PLCOPEN_SCHEMA} (put shared/ beside the checkout or set DELTAPLC_SHARED_DIR; see README.md)")
  message(WARNING "PLCopen XML schema tests will FAIL: ${plcopen_schema_missing}")
endif()

function(plcopen_project name)
  set(xml ${CMAKE_CURRENT_BINARY_DIR}/${name}.xml)
  add_test(NAME plcopen_${name}_export COMMAND $<TARGET_FILE:stc> --plcopen-xml ${ARGN} -o ${xml})
  set_tests_properties(plcopen_${name}_export PROPERTIES FIXTURES_SETUP plcopen_${name})

  if(plcopen_schema_ok)
    add_test(NAME plcopen_${name}_schema COMMAND ${XMLLINT_EXECUTABLE} --noout --schema ${PLCOPEN_SCHEMA} ${xml})
  else()
    add_test(NAME plcopen_${name}_schema COMMAND ${Python3_EXECUTABLE} -c "import sys; sys.exit(sys.argv[1])"
             "${plcopen_schema_missing}")
  endif()
  set_tests_properties(plcopen_${name}_schema PROPERTIES FIXTURES_REQUIRED plcopen_${name})

  add_test(NAME plcopen_${name}_roundtrip
           COMMAND ${Python3_EXECUTABLE} ${PLCOPEN_CHECKER} roundtrip --stc $<TARGET_FILE:stc> --xml ${xml}
                   --work ${CMAKE_CURRENT_BINARY_DIR}/${name}_roundtrip ${ARGN})
  set_tests_properties(plcopen_${name}_roundtrip PROPERTIES FIXTURES_REQUIRED plcopen_${name})
endfunction()

file(GLOB fixture_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/*.st)
plcopen_project(fixture ${fixture_sources})

file(GLOB_RECURSE st_lib_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/st_lib/*.st)
if(st_lib_sources)
  list(SORT st_lib_sources)
  plcopen_project(st_lib ${st_lib_sources})
endif()

set(escaping_args escaping --stc $<TARGET_FILE:stc> --work ${CMAKE_CURRENT_BINARY_DIR}/escaping)
if(plcopen_schema_ok)
  list(APPEND escaping_args --xmllint ${XMLLINT_EXECUTABLE} --schema ${PLCOPEN_SCHEMA})
endif()
add_test(NAME plcopen_escaping COMMAND ${Python3_EXECUTABLE} ${PLCOPEN_CHECKER} ${escaping_args})
