# Issue 3 benchmarks: the compiled ST library (deltaplc_st) per call, against the Eigen reference
# model (deltaplc_sim) on the same ring of inputs. Ratio goals are in bench/run_all.py.
deltaplc_add_benchmark(bench_st_kinematics bench_st_kinematics.cpp)
target_link_libraries(bench_st_kinematics PRIVATE deltaplc_st_eigen deltaplc_sim)
target_compile_options(bench_st_kinematics PRIVATE -O2)
