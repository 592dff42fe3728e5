# Google Benchmark of the sim/ reference model (the baseline the ST implementation is compared with).
deltaplc_add_benchmark(bench_sim_reference bench_sim_reference.cpp)
target_link_libraries(bench_sim_reference PRIVATE deltaplc_sim)

# Cost of one plant step (3 CiA 402 drives + mechanism, 125 µs) and of a simulated millisecond.
deltaplc_add_benchmark(bench_sim_plant bench_plant_step.cpp)
target_link_libraries(bench_sim_plant PRIVATE deltaplc_plant)
