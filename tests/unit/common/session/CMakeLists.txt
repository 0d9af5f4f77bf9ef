# Session manifests and folders: round trip, the messages of malformed manifests, local time of day, a site's
# sessions and what is inconsistent among them.
thermolio_unit_test(test_common_session
  SOURCES SessionManifestTest.cpp SessionFolderTest.cpp
  LINK thermolio_common_session nlohmann_json::nlohmann_json)
