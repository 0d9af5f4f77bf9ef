# thermolio-ctl's DDS side (clients/ctl) against in-process peers over real Cyclone DDS on a private loopback
# domain (tests/unit/common/dds/LoopbackDomain): the fleet directory against the Health samples a stand-in
# rig publishes, and the command client against a stand-in rig that answers (or not) from raw DDS endpoints.
thermolio_unit_test(test_clients_ctl
  SOURCES
    FleetDirectoryTest.cpp
    CommandClientTest.cpp
    ${THERMOLIO_SOURCE_DIR}/tests/unit/common/dds/LoopbackDomain.cpp
  LINK thermolio_client_ctl)
