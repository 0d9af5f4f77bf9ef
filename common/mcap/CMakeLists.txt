# thermolio_common_mcap: hand-written MCAP reader/writer (no C++ MCAP library is packaged for Debian).
thermolio_library(thermolio_common_mcap
  SOURCES
    ByteSource.cpp
    ChunkBuilder.cpp
    Compressor.cpp
    Decompressor.cpp
    FileSink.cpp
    FileStart.cpp
    McapError.cpp
    McapReader.cpp
    McapWriter.cpp
    MessageIndexBuilder.cpp
    Opcode.cpp
    RecordDecoder.cpp
    RecordEncoder.cpp
    RecordStream.cpp
    Recovery.cpp
    SummaryBuilder.cpp
  PUBLIC_LINK thermolio_common_util
  PRIVATE_LINK
    PkgConfig::ZSTD
    PkgConfig::LZ4)
