# thermolio_common_recording: the MCAP layout of Thermo-LIO recordings (schemas, channels per topic and device)
# and reading the raw topics back (RawTopics).
thermolio_library(thermolio_common_recording
  SOURCES TopicChannels.cpp RawTopics.cpp
  PUBLIC_LINK thermolio_common_dds thermolio_common_mcap)
