# host_ui: the web HMI. The front end (web/, npm packages pinned by package-lock.json: uPlot, three.js,
# esbuild) is bundled here at build time into build/host_ui/web (app.js, app.css, the pages), which
# the Python gateway (deltaplc_hmi/, run by `deltaplc hmi serve`) serves; nothing is loaded from the
# internet at run time. `npm ci` runs when package-lock.json changed (quiet when up to date).
if(NOT DELTAPLC_HAVE_LCM)
  return()
endif()
find_program(DELTAPLC_NPM npm)
if(NOT DELTAPLC_NPM)
  message(WARNING "npm not found (scripts/install-deps.sh installs it): the HMI front end is not built")
  return()
endif()
set(_src ${CMAKE_CURRENT_SOURCE_DIR}/web)
set(DELTAPLC_HMI_WEB ${CMAKE_BINARY_DIR}/host_ui/web CACHE INTERNAL "")
set(_stamp ${CMAKE_BINARY_DIR}/host_ui/npm-ci.stamp)
add_custom_command(OUTPUT ${_stamp}
  COMMAND ${DELTAPLC_NPM} ci --no-audit --no-fund --silent
  COMMAND ${CMAKE_COMMAND} -E touch ${_stamp}
  WORKING_DIRECTORY ${_src}
  DEPENDS ${_src}/package.json ${_src}/package-lock.json
  COMMENT "npm ci (host_ui/web)")
file(GLOB _js CONFIGURE_DEPENDS ${_src}/src/*.js ${_src}/src/*.css)
add_custom_command(OUTPUT ${DELTAPLC_HMI_WEB}/app.js ${DELTAPLC_HMI_WEB}/app.css ${DELTAPLC_HMI_WEB}/index.html
                          ${DELTAPLC_HMI_WEB}/login.html
  COMMAND ${_src}/node_modules/.bin/esbuild src/main.js --bundle --minify --target=es2020 --log-level=warning
          --outfile=${DELTAPLC_HMI_WEB}/app.js
  COMMAND ${CMAKE_COMMAND} -E copy ${_src}/index.html ${_src}/login.html ${DELTAPLC_HMI_WEB}/
  WORKING_DIRECTORY ${_src}
  DEPENDS ${_stamp} ${_js} ${_src}/index.html ${_src}/login.html
  COMMENT "esbuild: HMI front end -> ${DELTAPLC_HMI_WEB}")
add_custom_target(hmi_web ALL DEPENDS ${DELTAPLC_HMI_WEB}/app.js ${DELTAPLC_HMI_WEB}/index.html deltaplc_lcmtypes_gen)
