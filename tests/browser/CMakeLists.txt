# Browser tests: the web app in Debian's chromium against the real programs on loopback. Slow (minutes) and
# labelled "browser", so they run alone: ctest -L browser. They need the programs and the bundled web app.
find_program(THERMOLIO_NODE NAMES node nodejs REQUIRED)
# view-live runs the simulator, whose GigE Vision and Livox ports on 127.0.0.1 are fixed: the gige_loopback
# lock keeps it apart from the integration tests that do the same. view-fleet needs no fixed port.
set(browser_tests "view-live:gige_loopback" "view-fleet:")
foreach(entry ${browser_tests})
  string(REPLACE ":" ";" parts "${entry}:")
  list(GET parts 0 name)
  list(GET parts 1 lock)
  add_test(NAME browser.${name} COMMAND ${THERMOLIO_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.mjs)
  set_tests_properties(browser.${name} PROPERTIES LABELS browser TIMEOUT 600
    ENVIRONMENT "THERMOLIO_BIN=${THERMOLIO_RUNTIME_DIR};THERMOLIO_SOURCE_DIR=${THERMOLIO_SOURCE_DIR};THERMOLIO_BUILD_DIR=${CMAKE_BINARY_DIR}")
  if(lock)
    set_tests_properties(browser.${name} PROPERTIES RESOURCE_LOCK ${lock})
  endif()
endforeach()
