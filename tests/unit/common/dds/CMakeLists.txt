include(${CycloneDDS_DIR}/idlc/Generate.cmake)
# The tests' own type for topics outside the catalogue (TopicSpecTest.cpp), generated for test_common_dds only.
idlc_generate(TARGET thermolio_test_dds_idl FILES ${CMAKE_CURRENT_SOURCE_DIR}/TestSample.idl
              WARNINGS no-implicit-extensibility)

thermolio_unit_test(test_common_dds
  SOURCES
    LoopbackDomain.cpp
    CatalogueTest.cpp
    ErrorTest.cpp
    ParticipantTest.cpp
    PubSubTest.cpp
    DeliveryTest.cpp
    SerializedReaderTest.cpp
    TopicSpecTest.cpp
    WaitSetTest.cpp
    CdrTest.cpp
  LINK thermolio_common_dds thermolio_common_status thermolio_test_dds_idl GTest::gmock)

# The Cyclone DDS profiles of deploy/cyclonedds (ProfileTest.cpp), an executable of their own: each test
# loads a profile into the process's Cyclone configuration.
thermolio_unit_test(test_common_dds_profiles
  SOURCES ProfileTest.cpp
  LINK thermolio_common_dds)
