# plc/ hosted by the runtime on the simulated robot: one MotionTask scan (BM_PlcMotionScan, goal
# <= 5 us median in bench/run_all.py) and one simulated millisecond of the whole closed loop
# (BM_RuntimeClosedLoop1ms, with its real-time factor).
deltaplc_add_benchmark(bench_plc bench_plc.cpp)
target_link_libraries(bench_plc PRIVATE deltaplc_runtime_cli)
