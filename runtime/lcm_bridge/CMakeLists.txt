# The LCM bridge (lcm_bridge.hpp) and its command-line hook (cli_hook.hpp), compiled into the front
# end's library deltaplc_runtime_cli (the bridge drives the delta application of cli/).
if(DELTAPLC_HAVE_LCM)
  target_sources(deltaplc_runtime_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/lcm_bridge.cpp
                                              ${CMAKE_CURRENT_SOURCE_DIR}/cli_hook.cpp
                                              ${CMAKE_CURRENT_SOURCE_DIR}/download_service.cpp
                                              ${CMAKE_CURRENT_SOURCE_DIR}/download_hook.cpp)
  target_link_libraries(deltaplc_runtime_cli PRIVATE deltaplc_lcmtypes)
else()
  target_sources(deltaplc_runtime_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli_hook_without_lcm.cpp
                                              ${CMAKE_CURRENT_SOURCE_DIR}/download_hook_without_lcm.cpp)
endif()
target_include_directories(deltaplc_runtime_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
