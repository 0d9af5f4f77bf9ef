#pragma once
// The writer's file: unbuffered POSIX writes, so a record we have handed to write() is in the kernel's
// hands the moment write() returns and a crash of our process cannot lose it. A failed write is rolled
// back (ftruncate to where it started), which keeps the file a clean sequence of whole records.
#include <cstdint>
#include <filesystem>
#include <initializer_list>

#include "common/mcap/Records.hpp"
#include "common/util/Crc32.hpp"

namespace thermolio::mcap {

class FileSink {
 public:
  FileSink() = default;
  // Creates (or truncates) path. Throws McapError naming the path and strerror.
  static FileSink create(const std::filesystem::path& path);
  ~FileSink();
  FileSink(FileSink&& other) noexcept;
  FileSink& operator=(FileSink&& other) noexcept;
  FileSink(const FileSink&) = delete;
  FileSink& operator=(const FileSink&) = delete;

  // Writes the pieces back to back. All or nothing: on failure the file is truncated back to offset()
  // (best effort) and McapError is thrown.
  void write(std::initializer_list<ByteSpan> pieces);
  // fdatasync: the data, and the file size, are on the disk when this returns.
  void sync();
  // fsync of the containing directory, so the file's name survives a power loss too.
  void sync_directory();
  void close();

  bool is_open() const { return fd_ >= 0; }
  std::uint64_t offset() const { return offset_; }
  // CRC-32 of every byte written so far (the Data End record's data_section_crc, read before writing it).
  std::uint32_t crc() const { return crc_.value(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  // Drops a partly written tail after a failed write; best effort.
  void truncate_to(std::uint64_t offset) noexcept;

  int fd_ = -1;
  std::uint64_t offset_ = 0;
  util::Crc32 crc_;
  std::filesystem::path path_;
};

}  // namespace thermolio::mcap
