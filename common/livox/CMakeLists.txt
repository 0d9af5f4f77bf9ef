# thermolio_common_livox: the Livox SDK1 wire protocol (Mid-40/Mid-70/Avia/Horizon), written by hand because
# the Livox SDK is not packaged for Debian. Both directions, for the daemon's driver and the simulator's emulator.
thermolio_library(thermolio_common_livox
  SOURCES
    Commands.cpp
    CommandFrame.cpp
    Crc.cpp
    DataPacket.cpp
    ProtocolError.cpp
    StatusCode.cpp)
target_link_libraries(thermolio_common_livox PUBLIC thermolio_common_util)
