# thermolio_common_recording: the MCAP layout of Thermo-LIO recordings (schemas, channels per topic and device).
thermolio_library(thermolio_common_recording
  SOURCES TopicChannels.cpp
  PUBLIC_LINK thermolio_common_dds thermolio_common_mcap)
