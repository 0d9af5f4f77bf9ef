# thermolio-record (clients/record) without a daemon: McapSink's parts (split by size and by time) read back
# with our MCAP reader against the samples written; `thermolio-record info` on a recording written here with
# the plain MCAP writer (known counts, devices, times; cut short; not MCAP); the Recorder's topic choice, and
# a recording over real DDS on a private loopback domain against the commands a stand-in client published.
find_package(nlohmann_json REQUIRED)
thermolio_unit_test(test_clients_record
  SOURCES
    McapSinkTest.cpp
    InfoCommandTest.cpp
    RecorderTest.cpp
    ${THERMOLIO_SOURCE_DIR}/tests/unit/common/dds/LoopbackDomain.cpp
  LINK thermolio_client_record thermolio_common_mcap thermolio_common_recording nlohmann_json::nlohmann_json)
