# thermolio_common_session: a saved session folder (the daemon's `save`, or --save-out at exit) as the unit of
# offline analysis: its manifest (session.json) and the checks of one folder and of a site of many.
thermolio_library(thermolio_common_session
  SOURCES SessionManifest.cpp SessionFolder.cpp
  PUBLIC_LINK nlohmann_json::nlohmann_json
  PRIVATE_LINK thermolio_common_util)
