# deltaplc_plot: PNG writer and line plots shared by the host tools (deltaplc plan, deltaplc-experiments).
add_library(deltaplc_plot STATIC src/png_plot.cpp src/font5x7.cpp)
target_include_directories(deltaplc_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(deltaplc_plot PUBLIC cxx_std_17)
