# deltaplc_canopen: CAN transports (SocketCAN, in-process), the CiA 301/402 master and the I/O
# driver that maps the drives on the bus to the process image (runtime/canopen/README.md).
add_library(deltaplc_canopen STATIC
  src/can.cpp
  src/od.cpp
  src/pdo.cpp
  src/sdo.cpp
  src/master.cpp
  src/socketcan.cpp
  src/canopen_io.cpp)
target_include_directories(deltaplc_canopen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(deltaplc_canopen PUBLIC deltaplc_runtime Threads::Threads)

# The command line's bus I/O (--io socketcan:IFACE, --io canopen-sim); canopen-sim needs the drive simulator.
add_library(deltaplc_canopen_cli STATIC src/cli_io.cpp)
target_link_libraries(deltaplc_canopen_cli PUBLIC deltaplc_canopen PRIVATE deltaplc_drive_sim)
