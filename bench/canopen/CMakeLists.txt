# CANopen bus timing in a real kernel (user-mode Linux): SYNC jitter and SYNC → last TPDO with the
# SYNC from the task and from CAN_BCM, against cyclictest in the same kernel; bus load (bench/canopen/README.md).
add_executable(deltaplc-canopen-probe probe.cpp)
target_link_libraries(deltaplc-canopen-probe PRIVATE deltaplc_canopen)
deltaplc_add_benchmark(bench_canopen_bus launcher.cpp)
add_dependencies(bench_canopen_bus deltaplc-canopen-probe deltaplc-drive-sim)
target_compile_definitions(bench_canopen_bus PRIVATE DELTAPLC_UML_BENCH="${CMAKE_CURRENT_SOURCE_DIR}/uml_bench.py"
                                                     DELTAPLC_BUILD_DIR="${CMAKE_BINARY_DIR}")
