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
  cmd_kin.cpp
  cmd_dyn.cpp
  cmd_plan.cpp
)
target_link_libraries(deltaplc PRIVATE deltaplc_st deltaplc_plc deltaplc_plot)
