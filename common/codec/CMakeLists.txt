# thermolio_common_codec: the Draco thermal-cloud codec (ThermalCloud <-> checked, versioned byte string).
thermolio_library(thermolio_common_codec
  SOURCES
    CodecError.cpp
    CloudContainer.cpp
    DracoStreamCheck.cpp
    Quantisation.cpp
    ThermalCloudCodec.cpp
  PRIVATE_LINK draco::draco thermolio_common_util)
