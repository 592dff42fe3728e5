# Google Benchmark of the sim/ reference model (the baseline the ST implementation is compared with).
deltaplc_add_benchmark(bench_sim_reference bench_sim_reference.cpp)
target_link_libraries(bench_sim_reference PRIVATE deltaplc_sim)

# Frozen copy of the plant before the issue-5 speed work (namespace plant_baseline), compiled with the
# same options as deltaplc_plant, so that bench_sim_plant compares old and new in one run.
add_library(deltaplc_plant_baseline STATIC EXCLUDE_FROM_ALL
  baseline/params.cpp
  baseline/encoder.cpp
  baseline/delta_robot.cpp
  baseline/cia402.cpp
  baseline/plant.cpp
  baseline/kernel.cpp
)
target_link_libraries(deltaplc_plant_baseline PUBLIC deltaplc_sim)
target_compile_options(deltaplc_plant_baseline PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3> -fno-math-errno)

# Cost of one plant step (3 CiA 402 drives + mechanism, 125 µs) and of a simulated millisecond.
deltaplc_add_benchmark(bench_sim_plant bench_plant_step.cpp)
target_link_libraries(bench_sim_plant PRIVATE deltaplc_plant deltaplc_plant_baseline)
