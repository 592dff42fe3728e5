# st_lib: the portable ST library (Delta kinematics, Jacobian, dynamics, ...), compiled by stc into the
# C++ library `deltaplc_st` (namespace deltaplc_st) that host tools, benchmarks and the runtime link.
# Every .st file below st_lib/ belongs to the library (stc resolves names across files in any order).
file(GLOB_RECURSE _st_lib_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.st)
list(SORT _st_lib_sources)
set(DELTAPLC_ST_LIB_SOURCES ${_st_lib_sources} CACHE INTERNAL "st_lib sources")

stc_add_library(deltaplc_st SOURCES ${DELTAPLC_ST_LIB_SOURCES} NAMESPACE deltaplc_st PORTABLE)

# Eigen ↔ deltaplc_st conversions for the C++ that calls st_lib (header only).
add_library(deltaplc_st_eigen INTERFACE)
target_include_directories(deltaplc_st_eigen INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/interop/include)
target_link_libraries(deltaplc_st_eigen INTERFACE deltaplc_st Eigen3::Eigen)
