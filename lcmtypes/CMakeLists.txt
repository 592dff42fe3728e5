# LCM message types of deltaplc (package deltaplc, one type per file). C++ and Python bindings are
# generated here by lcm-gen at build time, never committed: build/lcmtypes/cpp/deltaplc/*.hpp
# (target deltaplc_lcmtypes) and build/lcmtypes/python/deltaplc/*.py (host_ui, tests/hmi).
# LCM itself is PyPI lcm 1.5.3 in the build's venv (requirements.txt, `make deps`): its wheel ships
# liblcm, the headers, lcm-gen and lcmConfig.cmake.
file(GLOB _venv_lcm_dirs ${CMAKE_BINARY_DIR}/venv/lib/python3*/site-packages/lib/lcm/cmake)
find_package(lcm 1.5.3 CONFIG QUIET GLOBAL HINTS ${_venv_lcm_dirs} ${DELTAPLC_LCM_DIR})
if(NOT lcm_FOUND)
  message(WARNING "LCM 1.5.3 not found in ${CMAKE_BINARY_DIR}/venv (run `make deps`): deltaplc-runtime is "
                  "built without --lcm, and the host_ui/HMI tests are not registered")
  set(DELTAPLC_HAVE_LCM OFF CACHE INTERNAL "")
  return()
endif()
set(DELTAPLC_HAVE_LCM ON CACHE INTERNAL "")
get_target_property(_lcm_lib lcm IMPORTED_LOCATION_RELEASE)
get_filename_component(DELTAPLC_LCM_LIBDIR ${_lcm_lib} DIRECTORY)
set(DELTAPLC_LCM_LIBDIR ${DELTAPLC_LCM_LIBDIR} CACHE INTERNAL "")
get_filename_component(DELTAPLC_LCM_BINDIR ${DELTAPLC_LCM_LIBDIR}/../bin ABSOLUTE)
set(DELTAPLC_LCM_BINDIR ${DELTAPLC_LCM_BINDIR} CACHE INTERNAL "")  # lcm-logger, lcm-logplayer

file(GLOB _types CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.lcm)
set(_out ${CMAKE_BINARY_DIR}/lcmtypes)
set(DELTAPLC_LCMTYPES_PYTHON ${_out}/python CACHE INTERNAL "")
set(_generated ${_out}/python/deltaplc/__init__.py)
foreach(t ${_types})
  get_filename_component(n ${t} NAME_WE)
  list(APPEND _generated ${_out}/cpp/deltaplc/${n}.hpp ${_out}/python/deltaplc/${n}.py)
endforeach()
add_custom_command(OUTPUT ${_generated}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${_out}/cpp ${_out}/python
  COMMAND lcm-gen --cpp --cpp-hpath ${_out}/cpp --python --ppath ${_out}/python ${_types}
  DEPENDS ${_types} lcm-gen
  COMMENT "lcm-gen: C++ and Python bindings of lcmtypes/*.lcm")
add_custom_target(deltaplc_lcmtypes_gen ALL DEPENDS ${_generated})
add_library(deltaplc_lcmtypes INTERFACE)
target_include_directories(deltaplc_lcmtypes INTERFACE ${_out}/cpp)
target_link_libraries(deltaplc_lcmtypes INTERFACE lcm)
add_dependencies(deltaplc_lcmtypes deltaplc_lcmtypes_gen)
