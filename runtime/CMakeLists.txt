# deltaplc-runtime: the soft-PLC runtime (library deltaplc_runtime) and its command-line front end
# (deltaplc-runtime). See runtime/README.md.
find_package(Threads REQUIRED)

add_library(deltaplc_runtime STATIC
  src/address.cpp
  src/duration.cpp
  src/io.cpp
  src/online.cpp
  src/os.cpp
  src/runtime.cpp
  src/stats.cpp
  src/value.cpp
  src/variables.cpp)
target_include_directories(deltaplc_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(deltaplc_runtime PUBLIC stc_support Threads::Threads)

# Loadable applications (stc --app files) and RETAIN storage: runtime/loader, runtime/retain.
add_library(deltaplc_runtime_loader STATIC loader/loader.cpp retain/retain.cpp)
target_include_directories(deltaplc_runtime_loader PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/loader/include
                                                          ${CMAKE_CURRENT_SOURCE_DIR}/retain/include)
target_link_libraries(deltaplc_runtime_loader PUBLIC deltaplc_runtime ${CMAKE_DL_LIBS})

# The configuration the front end hosts until the plc/ application is registered, also used by
# tests/runtime and bench/runtime. Its ST source lives with the tests.
stc_add_library(runtime_fixture
  SOURCES ${PROJECT_SOURCE_DIR}/tests/runtime/fixtures/fixture.st
  NAMESPACE runtime_fixture)

# The simulated robot (sim/ plant) as I/O driver and simulated plant, per plc/README.md's address map.
add_library(deltaplc_runtime_plant_io STATIC plant_io/plant_io.cpp)
target_include_directories(deltaplc_runtime_plant_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/plant_io/include)
target_link_libraries(deltaplc_runtime_plant_io PUBLIC deltaplc_runtime deltaplc_plant)

# Front end: the hosted applications are listed in cli/applications.cpp.
add_library(deltaplc_runtime_cli STATIC
  cli/command_line.cpp
  cli/applications.cpp
  cli/delta_application.cpp
  cli/delta_checks.cpp
  cli/fixture_application.cpp
  cli/app_file_application.cpp
  cli/session.cpp
  cli/front_end.cpp
  cli/summary.cpp
  cli/terminal.cpp)
target_include_directories(deltaplc_runtime_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(deltaplc_runtime_cli PUBLIC deltaplc_runtime deltaplc_runtime_plant_io deltaplc_runtime_loader deltaplc_canopen_cli PRIVATE runtime_fixture deltaplc_plc)
# The LCM bridge for host programs and the web HMI (issue 15): --lcm URL.
add_subdirectory(lcm_bridge)

add_executable(deltaplc-runtime cli/main.cpp)
target_link_libraries(deltaplc-runtime PRIVATE deltaplc_runtime_cli)
add_subdirectory(canopen)
