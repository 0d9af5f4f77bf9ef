# thermolio_common_recording: the MCAP layout of Thermo-LIO recordings (schemas, channels per topic and device)
# the raw messages a sample is written as (RawMessages) and reading the raw topics back (RawTopics).
thermolio_library(thermolio_common_recording
  SOURCES TopicChannels.cpp RawMessages.cpp RawTopics.cpp
  PUBLIC_LINK thermolio_common_dds thermolio_common_mcap thermolio_common_livox)
