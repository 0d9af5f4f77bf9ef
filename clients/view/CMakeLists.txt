# thermolio-view: the gateway (DDS or a recording -> HTTP + WebSocket) and the web app it serves (web/).
# Only HttpServer.cpp sees Boost.Beast; the rest is plain code the unit tests and the fuzzer drive.
find_package(Boost 1.74 REQUIRED)

# What parses bytes from browsers (URLs, command bodies, page messages): alone, so its fuzz target
# (tests/fuzz/view) builds it without DDS.
thermolio_library(thermolio_client_view_text
  SOURCES HttpTypes.cpp UrlText.cpp StaticFiles.cpp CommandRequest.cpp PageMessage.cpp
  PUBLIC_LINK nlohmann_json::nlohmann_json)

thermolio_library(thermolio_client_view
  SOURCES Frame.cpp ClientQueue.cpp MessageJson.cpp ModelStore.cpp Hub.cpp
  PUBLIC_LINK thermolio_client_view_text thermolio_common_status thermolio_common_dds nlohmann_json::nlohmann_json)

thermolio_library(thermolio_client_view_server
  SOURCES ApiRouter.cpp CommandGateway.cpp DdsSource.cpp RecordingSource.cpp HttpServer.cpp
  PUBLIC_LINK thermolio_client_view thermolio_client_ctl thermolio_common_mcap
  PRIVATE_LINK thermolio_common_fusion thermolio_common_mapio thermolio_common_util Boost::headers spdlog::spdlog)

thermolio_program(thermolio-view SOURCES main.cpp
  LINK thermolio_client_view_server thermolio_common_util CLI11::CLI11 spdlog::spdlog)

# The gateway is built with the app it serves (THERMOLIO_TARGETS=thermolio-view gets both).
add_subdirectory(web)
add_dependencies(thermolio-view thermolio-view-web)
