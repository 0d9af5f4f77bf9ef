find_package(OpenSSL REQUIRED)
find_package(ZLIB REQUIRED)

# The version every program reports: project version plus `git describe` when built from a checkout.
execute_process(COMMAND git describe --always --dirty --tags WORKING_DIRECTORY ${THERMOLIO_SOURCE_DIR}
                OUTPUT_VARIABLE _git_describe OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(_git_describe)
  set(THERMOLIO_VERSION_STRING "${PROJECT_VERSION} (${_git_describe})")
else()
  set(THERMOLIO_VERSION_STRING "${PROJECT_VERSION}")
endif()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/Version.cpp CONTENT
  "#include \"common/util/Version.hpp\"\nnamespace thermolio::util {\nstd::string_view software_version() { return \"@THERMOLIO_VERSION_STRING@\"; }\n}  // namespace thermolio::util\n" @ONLY)

thermolio_library(thermolio_common_util
  SOURCES Time.cpp Sha256.cpp Crc32.cpp Folders.cpp Logging.cpp TumFormat.cpp TumDegenerateNotes.cpp TextCells.cpp ${CMAKE_CURRENT_BINARY_DIR}/Version.cpp
  PUBLIC_LINK spdlog::spdlog
  PRIVATE_LINK OpenSSL::Crypto ZLIB::ZLIB)
