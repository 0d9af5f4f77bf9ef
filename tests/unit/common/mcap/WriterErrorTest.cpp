// I/O errors: a clear McapError (path + strerror), a file left readable, no further writes.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "common/mcap/Opcode.hpp"
#include "common/mcap/Recovery.hpp"
#include "tests/unit/common/mcap/McapTestSupport.hpp"

namespace thermolio::mcap {
namespace {

std::string what_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const McapError& e) {
    return e.what();
  }
  return "(no McapError)";
}

// A small tmpfs mounted on a scratch directory. Needs CAP_SYS_ADMIN (root in our containers and CI);
// elsewhere mounted() is false and error() says why.
class TmpfsMount {
 public:
  TmpfsMount(const std::filesystem::path& dir, const char* options, unsigned long flags) : dir_(dir) {
    if (::mount("tmpfs", dir.c_str(), "tmpfs", MS_NOSUID | MS_NODEV | flags, options) == 0) {
      mounted_ = true;
    } else {
      error_ = std::string("mount -t tmpfs -o ") + options + " " + dir.string() + ": " + std::strerror(errno);
    }
  }
  ~TmpfsMount() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  TmpfsMount(const TmpfsMount&) = delete;
  TmpfsMount& operator=(const TmpfsMount&) = delete;
  bool mounted() const { return mounted_; }
  const std::string& error() const { return error_; }

 private:
  std::filesystem::path dir_;
  bool mounted_ = false;
  std::string error_;
};

TEST(WriterErrors, MissingDirectoryNamesPathAndCause) {
  test::ScratchDir dir;
  const auto path = dir / "no/such/dir/run.mcap";
  McapWriter writer;
  const std::string what = what_of([&] { writer.open(path); });
  EXPECT_NE(what.find(path.string()), std::string::npos) << what;
  EXPECT_NE(what.find("No such file or directory"), std::string::npos) << what;
  EXPECT_FALSE(writer.is_open());
}

TEST(WriterErrors, UnwritableDirectory) {
  test::ScratchDir dir;
  const auto locked = dir / "locked";
  std::filesystem::create_directory(locked);
  std::optional<TmpfsMount> ro;
  std::string expected;
  if (::geteuid() != 0) {
    std::filesystem::permissions(locked,
                                 std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
    expected = std::strerror(EACCES);
  } else {
    // Root ignores permission bits; a read-only file system stops root too.
    ro.emplace(locked, "size=16k", MS_RDONLY);
    if (!ro->mounted()) GTEST_SKIP() << "running as root and cannot mount a read-only tmpfs: " << ro->error();
    expected = std::strerror(EROFS);
  }
  const auto path = locked / "run.mcap";
  McapWriter writer;
  const std::string what = what_of([&] { writer.open(path); });
  EXPECT_NE(what.find(path.string()), std::string::npos) << what;
  EXPECT_NE(what.find("cannot create file"), std::string::npos) << what;
  EXPECT_NE(what.find(expected), std::string::npos) << what;
  if (!ro) std::filesystem::permissions(locked, std::filesystem::perms::owner_all);  // so ScratchDir can go
}

TEST(WriterErrors, DevFullReportsNoSpace) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "/dev/full is missing";
  McapWriter writer;
  const std::string what = what_of([&] { writer.open("/dev/full"); });
  EXPECT_NE(what.find("/dev/full"), std::string::npos) << what;
  EXPECT_NE(what.find(std::strerror(ENOSPC)), std::string::npos) << what;
  EXPECT_TRUE(writer.failure().has_value());
  EXPECT_THROW(writer.add_channel(0, "/t", "json"), McapError) << "a failed writer refuses writes";
  writer.close();  // does not throw: the error was reported already
}

TEST(WriterErrors, DiskFullKeepsFlushedChunksReadable) {
  test::ScratchDir dir;
  const auto mnt = dir / "small";
  std::filesystem::create_directory(mnt);
  TmpfsMount fs(mnt, "size=64k", 0);
  if (!fs.mounted()) GTEST_SKIP() << "cannot mount a 64 kB tmpfs to fill up (needs root): " << fs.error();

  for (Compression c : {Compression::None, Compression::Lz4}) {
    SCOPED_TRACE(test::name_of(c));
    const auto path = mnt / "full.mcap";
    WriterOptions options;
    options.compression = c;
    McapWriter writer;
    writer.open(path, options);
    const auto ch = writer.add_channel(0, "/thermal", "x-raw");
    std::string what;
    std::uint32_t i = 0;
    for (; i < 100000 && what.empty(); ++i) {
      ByteVector data(1000);
      for (std::size_t k = 0; k < data.size(); ++k)
        data[k] = std::byte(static_cast<std::uint8_t>((k * 131 + i) ^ (k >> 3)));
      what = what_of([&] {
        writer.write_message(ch, i, i, i, data);
        if (i % 8 == 7) writer.flush();
      });
      if (what == "(no McapError)") what.clear();
    }
    ASSERT_FALSE(what.empty()) << "the 64 kB file system never filled up";
    EXPECT_NE(what.find(path.string()), std::string::npos) << what;
    EXPECT_NE(what.find(std::strerror(ENOSPC)), std::string::npos) << what;
    EXPECT_TRUE(writer.failure().has_value());
    const Statistics on_disk = writer.written_statistics();
    EXPECT_GT(on_disk.message_count, 0u);
    EXPECT_EQ(on_disk.message_count % 8, 0u) << "only whole flushed chunks are on disk";
    EXPECT_NE(what_of([&] { writer.write_message(ch, i, i, i, {}); }).find("refused"), std::string::npos);
    EXPECT_NE(what_of([&] { writer.flush(); }).find("refused"), std::string::npos);
    EXPECT_NO_THROW(writer.close());

    // Whether or not the best-effort summary fitted, the file reads as the flushed chunks, with no damage.
    const McapReader reader(path);
    EXPECT_EQ(reader.statistics().message_count, on_disk.message_count);
    EXPECT_EQ(reader.status().data_error, "");
    EXPECT_EQ(test::read_all(reader).size(), on_disk.message_count);
    std::filesystem::remove(path);
  }
}

}  // namespace
}  // namespace thermolio::mcap
