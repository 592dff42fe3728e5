# deltaplc_plot: the host tools' bridge to the pinned Python environment (requirements.txt, made by
# `make deps` as build/venv): figures are drawn by matplotlib in deltaplc_plot.py from data files the
# C++ writes (CSV + a JSON figure spec); the TOPP-RA bound runs in tools/deltaplc/toppra_bound.py.
add_library(deltaplc_plot STATIC src/python.cpp)
target_include_directories(deltaplc_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(deltaplc_plot PUBLIC cxx_std_17)
target_compile_definitions(deltaplc_plot PRIVATE
  DELTAPLC_DEFAULT_PYTHON="${DELTAPLC_VENV_PYTHON}"
  DELTAPLC_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/deltaplc_plot.py"
  DELTAPLC_TOOLS_DIR="${CMAKE_SOURCE_DIR}/tools")
