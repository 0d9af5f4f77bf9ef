# The web app is bundled from the npm packages pinned in package-lock.json at build time, into the build's
# share/thermolio/web where thermolio-view serves it from (PROTOCOL.md): no CDN at run time. Rebuilt only
# when a source file, the build script or the lockfile changes.
find_program(THERMOLIO_NODE NAMES node nodejs)
if(NOT THERMOLIO_NODE)
  set(THERMOLIO_NODE node)  # the check below names the missing tool when the target runs
endif()

set(web_out ${CMAKE_BINARY_DIR}/share/thermolio/web)
file(GLOB web_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*)
set(web_outputs ${web_out}/index.html ${web_out}/app.js ${web_out}/decode-worker.js ${web_out}/style.css
                ${web_out}/draco_decoder.wasm)

add_custom_command(
  OUTPUT ${web_outputs}
  COMMAND ${CMAKE_COMMAND} -DWEB_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DNODE=${THERMOLIO_NODE} -P
          ${CMAKE_CURRENT_SOURCE_DIR}/CheckNodeModules.cmake
  COMMAND ${THERMOLIO_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs --out ${web_out}
  DEPENDS ${web_sources} ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
          ${CMAKE_CURRENT_SOURCE_DIR}/CheckNodeModules.cmake
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  COMMENT "Bundling the thermolio-view web app into share/thermolio/web"
  VERBATIM)
add_custom_target(thermolio-view-web ALL DEPENDS ${web_outputs})
