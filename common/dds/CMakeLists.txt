thermolio_library(thermolio_common_dds
  SOURCES Error.cpp Qos.cpp TopicCatalogue.cpp Participant.cpp Matching.cpp SerializedReader.cpp WaitSet.cpp Cdr.cpp
  PUBLIC_LINK thermolio_idl CycloneDDS::ddsc)
