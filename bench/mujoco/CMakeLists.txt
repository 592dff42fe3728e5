# The plant against MuJoCo (issue 14): MuJoCo's C library and headers as the pinned PyPI wheel ships
# them (requirements.txt: mujoco), taken from the build's venv (`make deps` → $(BUILD)/venv).
file(GLOB _mujoco_dir LIST_DIRECTORIES true ${CMAKE_BINARY_DIR}/venv/lib/python3*/site-packages/mujoco)
file(GLOB _mujoco_lib ${CMAKE_BINARY_DIR}/venv/lib/python3*/site-packages/mujoco/libmujoco.so.*)
if(_mujoco_dir AND _mujoco_lib AND EXISTS "${_mujoco_dir}/include/mujoco/mujoco.h")
  list(GET _mujoco_lib 0 _mujoco_lib)
  deltaplc_add_benchmark(bench_mujoco bench_mujoco.cpp)
  target_include_directories(bench_mujoco SYSTEM PRIVATE ${_mujoco_dir}/include)
  target_link_libraries(bench_mujoco PRIVATE deltaplc_plant deltaplc_sim ${_mujoco_lib})
  set_target_properties(bench_mujoco PROPERTIES BUILD_RPATH ${_mujoco_dir})
else()
  # bench/run_all.py reports the goal's benchmarks missing (a failed goal), never a silent pass
  message(WARNING "bench_mujoco not built: no MuJoCo in ${CMAKE_BINARY_DIR}/venv (run `make deps`)")
endif()
