# Issue 5 benchmarks: one control cycle of the compiled ST controllers (deltaplc_st), stc-generated
# C++ at -O2 like bench/st_lib. Inputs come from the Eigen reference model (deltaplc_sim).
deltaplc_add_benchmark(bench_st_control bench_st_control.cpp)
target_link_libraries(bench_st_control PRIVATE deltaplc_st_eigen deltaplc_sim)
target_compile_options(bench_st_control PRIVATE -O2)
