# Run by the thermolio-view-web target before bundling: fails with what to do when node or the npm packages
# are missing, instead of esbuild's "Cannot find package" from deep inside node.
# cmake -DWEB_DIR=... -DNODE=... -P CheckNodeModules.cmake
execute_process(COMMAND ${NODE} --version RESULT_VARIABLE node_rc OUTPUT_QUIET ERROR_QUIET)
if(NOT node_rc EQUAL 0)
  message(FATAL_ERROR "thermolio-view-web: node (${NODE}) does not run; run deploy/install-deps.sh")
endif()
foreach(package three draco3d esbuild)
  if(NOT EXISTS ${WEB_DIR}/node_modules/${package}/package.json)
    message(FATAL_ERROR "thermolio-view-web: ${WEB_DIR}/node_modules/${package} is missing; "
                        "run deploy/install-deps.sh (it runs npm ci in clients/view/web)")
  endif()
endforeach()
# deploy/install-deps.sh leaves a copy of the lockfile it installed from: a lockfile changed since means the
# packages on disk are not the ones pinned.
set(stamp ${WEB_DIR}/node_modules/.thermolio-lock)
if(EXISTS ${stamp})
  file(SHA256 ${stamp} installed)
  file(SHA256 ${WEB_DIR}/package-lock.json pinned)
  if(NOT installed STREQUAL pinned)
    message(FATAL_ERROR "thermolio-view-web: package-lock.json changed since node_modules was installed; "
                        "run deploy/install-deps.sh")
  endif()
endif()
