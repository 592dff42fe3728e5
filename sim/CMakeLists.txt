# deltaplc_sim: independent C++/Eigen reference model of the Delta robot (kinematics, Lagrangian
# dynamics by automatic differentiation, fast closed forms). See sim/include/deltaplc/sim/*.hpp.
add_library(deltaplc_sim STATIC
  src/params.cpp
  src/kinematics.cpp
  src/dynamics.cpp
  src/dynamics_fast.cpp
)
add_library(deltaplc::sim ALIAS deltaplc_sim)
target_include_directories(deltaplc_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(deltaplc_sim PUBLIC Eigen3::Eigen)
target_compile_features(deltaplc_sim PUBLIC cxx_std_17)

# deltaplc_plant: the simulated robot on top of the reference model — motors (lag, saturation),
# friction, end stops, encoders, switches, CiA 402 drives in CST mode, the Plant facade.
# See sim/include/deltaplc/sim/plant/*.hpp.
add_library(deltaplc_plant STATIC
  src/plant/params.cpp
  src/plant/encoder.cpp
  src/plant/delta_robot.cpp
  src/plant/cia402.cpp
  src/plant/plant.cpp
  src/plant/kernel.cpp
)
add_library(deltaplc::plant ALIAS deltaplc_plant)
target_link_libraries(deltaplc_plant PUBLIC deltaplc_sim)
# The plant's inner loop (RK4 stages of kernel.cpp) is the cost of every closed-loop simulation:
# -O3 in every optimised configuration, -fno-math-errno so that sqrt inlines. No fast-math: the
# results stay IEEE-exact and deterministic.
target_compile_options(deltaplc_plant PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3> -fno-math-errno)

# The drives as CANopen nodes on a bus (sim/drive_sim/README.md).
add_subdirectory(drive_sim)
