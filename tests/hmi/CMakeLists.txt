# tests/hmi — the LCM host interface and the web HMI (issue 15), each test in its own network
# namespace (in_netns.sh: loopback multicast for LCM's udpm provider), with the venv's Python
# (pytest, lcm, aiohttp, playwright) and Debian's chromium. Registered when LCM is in the build.
add_executable(test_hmi_spsc_ring test_spsc_ring.cpp)
target_include_directories(test_hmi_spsc_ring PRIVATE ${PROJECT_SOURCE_DIR}/runtime/lcm_bridge)
target_link_libraries(test_hmi_spsc_ring PRIVATE GTest::gtest_main Threads::Threads)
add_test(NAME hmi.spsc_ring COMMAND test_hmi_spsc_ring)
if(NOT DELTAPLC_HAVE_LCM OR NOT TARGET hmi_web)
  message(WARNING "tests/hmi not registered: LCM or the HMI front end is missing (run `make deps`)")
  return()
endif()
set(_py ${DELTAPLC_VENV_PYTHON} -m pytest -q -p no:cacheprovider)
foreach(t lcm_bridge browser gateway users rates)
  add_test(NAME hmi.${t} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/in_netns.sh ${_py} ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.py)
  set_tests_properties(hmi.${t} PROPERTIES ENVIRONMENT "DELTAPLC_BUILD=${CMAKE_BINARY_DIR}" TIMEOUT 240)
endforeach()
# issue 11: the engineer's application download from the page (needs the loader's delta.dplc).
add_test(NAME hmi.download_ui COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/in_netns.sh ${_py} ${CMAKE_CURRENT_SOURCE_DIR}/test_download_ui.py)
set_tests_properties(hmi.download_ui PROPERTIES ENVIRONMENT "DELTAPLC_BUILD=${CMAKE_BINARY_DIR}" TIMEOUT 240)
