# plc: the PLC application (CONFIGURATION C_DeltaPlc) compiled by stc into the C++ library `deltaplc_plc`
# (namespace deltaplc_plc) that the runtime hosts. The ST sources are plc/*.st on top of st_lib.
file(GLOB DELTAPLC_PLC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.st)
list(SORT DELTAPLC_PLC_SOURCES)
set(DELTAPLC_PLC_SOURCES ${DELTAPLC_PLC_SOURCES} CACHE INTERNAL "plc sources")
# st_lib first: its data-type files precede plc/PlcTypes.st, which uses them (stc --portable checks the order)
stc_add_library(deltaplc_plc SOURCES ${DELTAPLC_ST_LIB_SOURCES} ${DELTAPLC_PLC_SOURCES} NAMESPACE deltaplc_plc PORTABLE)
