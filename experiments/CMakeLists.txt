# The chapter-5 experiments (issue 5): the stc-compiled ST (deltaplc_st) in closed loop with the
# plant (deltaplc_plant). Library deltaplc_experiments (closed loop, studies, report) and the program
# deltaplc-experiments (`make experiments`). See README.md.
add_library(deltaplc_experiments STATIC
  src/closed_loop.cpp
  src/studies.cpp
  src/report.cpp
  src/figures.cpp
)
target_include_directories(deltaplc_experiments PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(deltaplc_experiments PUBLIC deltaplc_st deltaplc_plant PRIVATE deltaplc_plot deltaplc_st_eigen)

add_executable(deltaplc-experiments src/main.cpp)
target_link_libraries(deltaplc-experiments PRIVATE deltaplc_experiments)
