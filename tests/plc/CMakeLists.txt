# tests/plc: ST unit tests of the PLC application (plc/), run by `stc test` against the application
# sources, st_lib and the scripted CiA 402 fake drive (FakeCia402.st, test support, not a test itself).
file(GLOB plc_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/plc/*.st)
list(SORT plc_sources)
file(GLOB plc_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.st)
foreach(f ${plc_tests})
  get_filename_component(n ${f} NAME_WE)
  stc_add_test(plc_${n} FILES ${plc_sources} ${DELTAPLC_ST_LIB_SOURCES}
               ${CMAKE_CURRENT_SOURCE_DIR}/FakeCia402.st ${f})
endforeach()

# The whole application exports to PLCopen TC6 XML (the exchange format of IEC 61131-3 IDEs) and the
# file validates against the schema (../shared beside the checkout, as on CI; DELTAPLC_SHARED_DIR).
# Without xmllint or the schema the test FAILS with the reason instead of vanishing (issue 14).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(PLC_XMLLINT xmllint)
set(DELTAPLC_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared CACHE PATH "the shared/ folder beside the checkout (PLCopen schema)")
set(PLC_TC6_SCHEMA ${DELTAPLC_SHARED_DIR}/schemas/tc6_xml_v201.xsd)
set(plc_xml ${CMAKE_CURRENT_BINARY_DIR}/deltaplc_plc.xml)
add_test(NAME plc_plcopen_xml_export
         COMMAND $<TARGET_FILE:stc> --plcopen-xml ${plc_sources} ${DELTAPLC_ST_LIB_SOURCES} -o ${plc_xml})
set_tests_properties(plc_plcopen_xml_export PROPERTIES FIXTURES_SETUP plc_xml)
if(PLC_XMLLINT AND EXISTS ${PLC_TC6_SCHEMA})
  add_test(NAME plc_plcopen_xml_schema COMMAND ${PLC_XMLLINT} --noout --schema ${PLC_TC6_SCHEMA} ${plc_xml})
else()
  set(_why "cannot validate against the PLCopen schema: xmllint '${PLC_XMLLINT}', schema ${PLC_TC6_SCHEMA} (put shared/ beside the checkout or set DELTAPLC_SHARED_DIR; see README.md)")
  message(WARNING "plc_plcopen_xml_schema will FAIL: ${_why}")
  add_test(NAME plc_plcopen_xml_schema COMMAND ${Python3_EXECUTABLE} -c "import sys; sys.exit(sys.argv[1])" "${_why}")
endif()
set_tests_properties(plc_plcopen_xml_schema PROPERTIES FIXTURES_REQUIRED plc_xml)
