# `deltaplc`: the host command-line tool. One source file per subcommand (cmd_*.cpp), registered in
# commands.cpp; the shared pieces are args (command-line parsing), output (JSON / text formatting)
# and st_bridge (thin adapters to the compiled ST types, no kinematics or dynamics of its own).
add_executable(deltaplc
  main.cpp
  commands.cpp
  args.cpp
  output.cpp
  st_bridge.cpp
  plc_bridge.cpp
  host_python.cpp
  cmd_kin.cpp
  cmd_dyn.cpp
  cmd_plan.cpp
  cmd_hmi.cpp
  cmd_build.cpp
  cmd_download.cpp
)
target_link_libraries(deltaplc PRIVATE deltaplc_st deltaplc_plc deltaplc_plot)
# `deltaplc hmi` (issue 15) runs host_ui's gateway with the venv's Python and the lcm-gen bindings.
target_compile_definitions(deltaplc PRIVATE DELTAPLC_HMI_PYTHON="${DELTAPLC_VENV_PYTHON}"
  DELTAPLC_HMI_SOURCE="${PROJECT_SOURCE_DIR}/host_ui" DELTAPLC_LCMTYPES_PYTHON="${CMAKE_BINARY_DIR}/lcmtypes/python"
  DELTAPLC_HMI_WEB_DIR="${CMAKE_BINARY_DIR}/host_ui/web")
# `deltaplc build` (issue 11) runs this build's stc --app.
target_compile_definitions(deltaplc PRIVATE DELTAPLC_STC="$<TARGET_FILE:stc>")
add_dependencies(deltaplc stc)
