# Browser tests: the web app in Debian's chromium against the real programs on loopback. Slow (minutes) and
# labelled "browser", so they run alone: ctest -L browser. They need the programs and the bundled web app.
find_program(THERMOLIO_NODE NAMES node nodejs REQUIRED)
set(browser_tests view-live)
foreach(name ${browser_tests})
  add_test(NAME browser.${name} COMMAND ${THERMOLIO_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.mjs)
  # gige_loopback: the simulator's GigE Vision and Livox ports on 127.0.0.1 are fixed (as in tests/integration).
  set_tests_properties(browser.${name} PROPERTIES LABELS browser TIMEOUT 600 RESOURCE_LOCK gige_loopback
    ENVIRONMENT "THERMOLIO_BIN=${THERMOLIO_RUNTIME_DIR};THERMOLIO_SOURCE_DIR=${THERMOLIO_SOURCE_DIR};THERMOLIO_BUILD_DIR=${CMAKE_BINARY_DIR}")
endforeach()
