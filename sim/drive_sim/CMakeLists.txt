# deltaplc_drive_sim + deltaplc-drive-sim: the plant's CiA 402 drives as CANopen nodes (sim/drive_sim/README.md).
add_library(deltaplc_drive_sim STATIC drive_sim.cpp)
target_include_directories(deltaplc_drive_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(deltaplc_drive_sim PUBLIC deltaplc_canopen deltaplc_plant)
add_executable(deltaplc-drive-sim main.cpp)
target_link_libraries(deltaplc-drive-sim PRIVATE deltaplc_drive_sim)
