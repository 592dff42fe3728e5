# Host-side tools (non-real-time PC side of the platform, thesis ch. 2.1). Each tool calls the
# compiled Structured Text library (deltaplc_st); none re-implements st_lib in C++.
add_subdirectory(plot)
add_subdirectory(deltaplc)
