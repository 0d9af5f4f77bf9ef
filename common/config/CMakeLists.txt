thermolio_library(thermolio_common_config
  SOURCES
    ConfigSchema.cpp
    KeyHelp.cpp
    TextRules.cpp
  PRIVATE_LINK yaml-cpp)
