# thermolio_common_radiometry: Planck's law, spectral responses, band radiance (quadrature and table) and the
# DN <-> temperature model with emissivity correction (paper §3.2), and whole frames through it (TemperatureImage).
thermolio_library(thermolio_common_radiometry
  SOURCES
    Planck.cpp
    SpectralResponse.cpp
    BandRadiance.cpp
    BandRadianceTable.cpp
    RadiometricModel.cpp
    GainOffsetFit.cpp
    TemperatureImage.cpp
  PUBLIC_LINK thermolio_common_config)
