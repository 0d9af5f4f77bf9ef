thermolio_library(thermolio_client_record
  SOURCES McapSink.cpp Recorder.cpp InfoCommand.cpp
  PUBLIC_LINK thermolio_common_dds thermolio_common_mcap thermolio_common_recording thermolio_common_util nlohmann_json::nlohmann_json)
thermolio_program(thermolio-record SOURCES main.cpp LINK thermolio_client_record CLI11::CLI11)
