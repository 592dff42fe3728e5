# tests/canopen: the CANopen master, transports and drive simulator (runtime/canopen, sim/drive_sim).
add_executable(test_canopen test_canopen.cpp)
target_link_libraries(test_canopen PRIVATE deltaplc_canopen deltaplc_drive_sim GTest::gtest_main)
target_compile_definitions(test_canopen PRIVATE DELTAPLC_EDS_FILE="${PROJECT_SOURCE_DIR}/sim/drive_sim/deltaplc_drive.eds")
gtest_discover_tests(test_canopen TEST_PREFIX "canopen." DISCOVERY_TIMEOUT 60)

# The whole robot through the CANopen stack in one process gives the same run as --io sim.
add_test(NAME canopen.inprocess_robot_equals_sim
  COMMAND ${CMAKE_COMMAND} -E env python3 ${CMAKE_CURRENT_SOURCE_DIR}/inprocess_robot.py $<TARGET_FILE:deltaplc-runtime>)

# Bus faults with the whole controller (plc/ on the in-process bus).
add_executable(test_bus_faults test_bus_faults.cpp)
target_link_libraries(test_bus_faults PRIVATE deltaplc_runtime_cli deltaplc_plc deltaplc_canopen deltaplc_drive_sim GTest::gtest_main)
gtest_discover_tests(test_bus_faults TEST_PREFIX "canopen." DISCOVERY_TIMEOUT 60)

# SocketCAN in a real kernel (user-mode Linux, hostfs root, vcan0): one boot runs the whole robot as
# two processes with a candump capture, the bus faults, and the python-canopen cross-checks
# (tests/canopen/uml/README.md). Needs user-mode-linux, can-utils, busybox-static (install-deps.sh)
# and the venv's canopen/python-can (requirements.txt).
add_test(NAME canopen.uml_socketcan
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/uml/uml_test.py ${CMAKE_BINARY_DIR} --timeout 540)
set_tests_properties(canopen.uml_socketcan PROPERTIES TIMEOUT 600 PROCESSORS 2)
