# thermolio_common_codec: the Draco thermal-cloud codec (ThermalCloud <-> checked, versioned byte string).
find_package(ZLIB REQUIRED)
thermolio_library(thermolio_common_codec
  SOURCES
    CodecError.cpp
    Crc32.cpp
    CloudContainer.cpp
    DracoStreamCheck.cpp
    Quantisation.cpp
    ThermalCloudCodec.cpp
  PRIVATE_LINK draco::draco ZLIB::ZLIB)
