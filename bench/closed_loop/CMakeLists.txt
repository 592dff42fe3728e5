# Closed loop of the chapter-5 experiments (experiments/): one CTC control cycle with trajectory
# sampling, one simulated millisecond of the loop, and its breakdown (plant alone, controller alone).
deltaplc_add_benchmark(bench_closed_loop bench_closed_loop.cpp)
target_link_libraries(bench_closed_loop PRIVATE deltaplc_experiments)
