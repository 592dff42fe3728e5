# Loadable applications, download and RETAIN (runtime/loader, runtime/retain, runtime/cli/session):
# ST projects that are not the Delta robot, built with `stc --app` into .dplc files and run by the
# unchanged deltaplc-runtime binary. The Python scripts use only the standard library.
set(_loader_dir ${CMAKE_CURRENT_BINARY_DIR}/apps)
set(_loader_apps "")
foreach(app conveyor:conveyor/conveyor.st conveyor_v2:conveyor/conveyor_v2.st counter:counter.st vartypes:vartypes.st)
  string(REPLACE ":" ";" parts ${app})
  list(GET parts 0 name)
  list(GET parts 1 src)
  add_custom_command(
    OUTPUT ${_loader_dir}/${name}.dplc
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_loader_dir}
    COMMAND $<TARGET_FILE:stc> --app ${_loader_dir}/${name}.dplc ${CMAKE_CURRENT_SOURCE_DIR}/${src}
    DEPENDS stc ${CMAKE_CURRENT_SOURCE_DIR}/${src} ${PROJECT_SOURCE_DIR}/codegen/support/include/stc/app_abi.hpp
    COMMENT "stc --app ${name}.dplc"
    VERBATIM)
  list(APPEND _loader_apps ${_loader_dir}/${name}.dplc)
endforeach()
# The Delta controller of plc/ as an application file: hosted by `--app delta --app-file`.
add_custom_command(
  OUTPUT ${_loader_dir}/delta.dplc
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_loader_dir}
  COMMAND $<TARGET_FILE:stc> --app ${_loader_dir}/delta.dplc ${DELTAPLC_PLC_SOURCES} ${DELTAPLC_ST_LIB_SOURCES}
  DEPENDS stc ${DELTAPLC_PLC_SOURCES} ${DELTAPLC_ST_LIB_SOURCES}
          ${PROJECT_SOURCE_DIR}/codegen/support/include/stc/app_abi.hpp
  COMMENT "stc --app delta.dplc (plc/ + st_lib/)"
  VERBATIM)
list(APPEND _loader_apps ${_loader_dir}/delta.dplc)
add_custom_target(loader_apps ALL DEPENDS ${_loader_apps})

set(_loader_env "DELTAPLC_RUNTIME=$<TARGET_FILE:deltaplc-runtime>" "DELTAPLC_STC=$<TARGET_FILE:stc>"
                "DELTAPLC_LOADER_APPS=${_loader_dir}" "DELTAPLC_LOADER_SRC=${CMAKE_CURRENT_SOURCE_DIR}"
                "DELTAPLC_TOOL=$<TARGET_FILE:deltaplc>")
foreach(group App Download Retain Delta Build VarTypes)
  string(TOLOWER ${group} lower)
  add_test(NAME loader.${lower}
           COMMAND ${DELTAPLC_VENV_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_loader.py -v Test${group})
  set_tests_properties(loader.${lower} PROPERTIES ENVIRONMENT "${_loader_env}" TIMEOUT 120
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()

# The power-cut campaign, short: 50 SIGKILLs (~12 s); every restore must be the newest valid copy
# and consistent, the age limit is loose (10 periods: fsync on a shared CI disk can take longer than
# a period; the copies' ages are reported in powercut_50.json). The full 1000, with the strict
# limit of two periods: `cmake --build build --target
# loader_powercut_1000` (~4 min) -> build/tests/loader/powercut_1000.json.
add_test(NAME loader.powercut_50
         COMMAND ${DELTAPLC_VENV_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/powercut.py $<TARGET_FILE:deltaplc-runtime>
                 ${_loader_dir}/counter.dplc ${CMAKE_CURRENT_BINARY_DIR}/powercut_50 --kills 50 --age-limit-periods 10
                 --json ${CMAKE_CURRENT_BINARY_DIR}/powercut_50.json)
set_tests_properties(loader.powercut_50 PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
add_custom_target(loader_powercut_1000
  COMMAND ${DELTAPLC_VENV_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/powercut.py $<TARGET_FILE:deltaplc-runtime>
          ${_loader_dir}/counter.dplc ${CMAKE_CURRENT_BINARY_DIR}/powercut_1000 --kills 1000 --seed 1000
          --json ${CMAKE_CURRENT_BINARY_DIR}/powercut_1000.json --png ${CMAKE_CURRENT_BINARY_DIR}/powercut_1000.png
  DEPENDS loader_apps deltaplc-runtime
  USES_TERMINAL)

# Downloads over real LCM (issue 11): `deltaplc download` and hand-made transfers, in a network
# namespace of their own (tests/hmi/in_netns.sh), ~10 s.
if(DELTAPLC_HAVE_LCM)
  add_test(NAME loader.lcm_download
           COMMAND ${PROJECT_SOURCE_DIR}/tests/hmi/in_netns.sh ${DELTAPLC_VENV_PYTHON}
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_lcm_download.py -v)
  set_tests_properties(loader.lcm_download PROPERTIES
    ENVIRONMENT "${_loader_env};PYTHONPATH=${DELTAPLC_LCMTYPES_PYTHON}"
    TIMEOUT 120 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()
