# thermolio_common_net: the one place for sockets (a bound UDP socket with kernel receive stamps), apart from
# the rest of common/, which is pure computation. The daemon's Livox driver and the simulator's Livox
# emulator both link it.
thermolio_library(thermolio_common_net SOURCES UdpSocket.cpp)
