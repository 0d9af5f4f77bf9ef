# thermolio_common_livox_scan: the driver side of the LIO for Livox sensors: point packets cut into the
# estimator's scans (ScanAssembler) and IMU samples in SI units, both fed to lio::LioPipeline (LivoxLioPipeline),
# so that common/lio knows no Livox type. Apart from thermolio_common_livox (the wire protocol), which the
# simulator's emulator links without the LIO.
thermolio_library(thermolio_common_livox_scan
  SOURCES
    ImuConversion.cpp
    LivoxLioPipeline.cpp
    ScanAssembler.cpp
  PUBLIC_LINK thermolio_common_livox thermolio_common_lio)
