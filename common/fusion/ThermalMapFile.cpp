#include "common/fusion/ThermalMapFile.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <bit>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <vector>

#include "common/util/Crc32.hpp"
#include "common/util/LittleEndian.hpp"

namespace thermolio::fusion {
namespace {

constexpr std::array<char, 5> kMagic{'T', 'L', 'M', 'A', 'P'};
constexpr std::size_t kHeaderSize = 16;
constexpr uint32_t kSectionCount = 4;
constexpr std::size_t kSectionFrame = 4 + 8;  // tag + length, before the payload
constexpr std::size_t kConfigBytes = 6 * 8;
constexpr std::size_t kTileRecordBytes = 3 * 4 + 8 + 8 + 4;
constexpr std::size_t kVoxelRecordBytes = 64;

constexpr uint32_t tag_of(const char (&t)[5]) {
  return static_cast<uint32_t>(static_cast<uint8_t>(t[0])) |
         static_cast<uint32_t>(static_cast<uint8_t>(t[1])) << 8 |
         static_cast<uint32_t>(static_cast<uint8_t>(t[2])) << 16 |
         static_cast<uint32_t>(static_cast<uint8_t>(t[3])) << 24;
}
constexpr uint32_t kTagConfig = tag_of("CONF");
constexpr uint32_t kTagSessions = tag_of("SESS");
constexpr uint32_t kTagTiles = tag_of("TILE");
constexpr uint32_t kTagVoxels = tag_of("VOXL");

std::string tag_name(uint32_t tag) {
  std::string s;
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((tag >> (8 * i)) & 0xFF);
    s += (c >= 0x20 && c < 0x7F) ? c : '?';
  }
  return s;
}

// Little-endian appends.
void put_u32(std::vector<uint8_t>& out, uint32_t v) { util::append_u32_le(out, v); }
void put_u64(std::vector<uint8_t>& out, uint64_t v) { util::append_u64_le(out, v); }
void put_u16(std::vector<uint8_t>& out, uint16_t v) { util::append_u16_le(out, v); }
void put_i32(std::vector<uint8_t>& out, int32_t v) { util::append_i32_le(out, v); }
void put_i64(std::vector<uint8_t>& out, int64_t v) { util::append_i64_le(out, v); }
void put_f32(std::vector<uint8_t>& out, float v) { util::append_f32_le(out, v); }
void put_f64(std::vector<uint8_t>& out, double v) { util::append_f64_le(out, v); }

// A file written through a buffer, with fsync before close; throws naming the path.
class FileWriter {
 public:
  explicit FileWriter(std::string path) : path_(std::move(path)) {
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd_ < 0) fail("cannot create");
  }
  ~FileWriter() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileWriter(const FileWriter&) = delete;
  FileWriter& operator=(const FileWriter&) = delete;

  void write(std::span<const uint8_t> bytes) {
    while (!bytes.empty()) {
      const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
      if (n < 0) {
        if (errno == EINTR) continue;
        fail("cannot write");
      }
      bytes = bytes.subspan(static_cast<std::size_t>(n));
    }
  }
  void finish() {
    if (::fsync(fd_) != 0) fail("cannot flush to disk");
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) fail("cannot close");
  }

 private:
  [[noreturn]] void fail(const char* what) {
    throw std::runtime_error("save_map: " + path_ + ": " + what + " (" + std::strerror(errno) + ")");
  }
  std::string path_;
  int fd_ = -1;
};

// Writes one section whose payload is produced in pieces: frame, pieces (CRC accumulated), CRC.
class SectionWriter {
 public:
  SectionWriter(FileWriter& file, uint32_t tag, uint64_t payload_length) : file_(file) {
    std::vector<uint8_t> frame;
    put_u32(frame, tag);
    put_u64(frame, payload_length);
    crc_ = util::crc32_update(0, frame);
    file_.write(frame);
  }
  void write(const std::vector<uint8_t>& piece) {
    crc_ = util::crc32_update(crc_, piece);
    file_.write(piece);
  }
  void finish() {
    std::vector<uint8_t> crc;
    put_u32(crc, crc_);
    file_.write(crc);
  }

 private:
  FileWriter& file_;
  uint32_t crc_ = 0;
};

// Bounds-checked little-endian reader; every failure names the source and the absolute offset.
class Reader {
 public:
  Reader(std::span<const uint8_t> bytes, const std::string& source) : bytes_(bytes), source_(source) {}

  [[noreturn]] void fail_at(std::size_t offset, const std::string& what) const {
    throw std::runtime_error(source_ + ": offset " + std::to_string(offset) + ": " + what);
  }
  std::size_t pos() const { return pos_; }
  std::size_t remaining() const { return bytes_.size() - pos_; }
  void need(std::size_t n, const char* field) const {
    if (remaining() < n) {
      fail_at(pos_, std::string("truncated: ") + field + " needs " + std::to_string(n) + " bytes, " +
                        std::to_string(remaining()) + " left");
    }
  }
  std::span<const uint8_t> take(std::size_t n, const char* field) {
    need(n, field);
    const std::span<const uint8_t> out = bytes_.subspan(pos_, n);
    pos_ += n;
    return out;
  }
  uint16_t u16(const char* field) { return util::load_u16_le(take(2, field).data()); }
  uint32_t u32(const char* field) { return util::load_u32_le(take(4, field).data()); }
  uint64_t u64(const char* field) { return util::load_u64_le(take(8, field).data()); }
  int32_t i32(const char* field) { return static_cast<int32_t>(u32(field)); }
  int64_t i64(const char* field) { return static_cast<int64_t>(u64(field)); }
  float f32(const char* field) { return std::bit_cast<float>(u32(field)); }
  double f64(const char* field) { return std::bit_cast<double>(u64(field)); }

 private:
  std::span<const uint8_t> bytes_;
  const std::string& source_;
  std::size_t pos_ = 0;
};

// A section's payload, checked (tag, length within the file, CRC) before any of it is parsed.
struct Section {
  std::size_t payload_offset;  // absolute, for messages
  std::span<const uint8_t> payload;
};

Section read_section(Reader& in, uint32_t expected_tag) {
  const std::size_t start = in.pos();
  const std::span<const uint8_t> frame = in.take(kSectionFrame, "section header");
  Reader f(frame, "");
  const uint32_t tag = f.u32("tag");
  const uint64_t length = f.u64("length");
  if (tag != expected_tag) {
    in.fail_at(start, "section \"" + tag_name(tag) + "\" where \"" + tag_name(expected_tag) + "\" belongs");
  }
  if (length > in.remaining() || in.remaining() - length < 4) {
    in.fail_at(start, "truncated: section \"" + tag_name(tag) + "\" announces " + std::to_string(length) +
                          " bytes and a CRC, " + std::to_string(in.remaining()) + " bytes follow");
  }
  const std::size_t payload_offset = in.pos();
  const std::span<const uint8_t> payload = in.take(static_cast<std::size_t>(length), "section payload");
  const std::size_t crc_offset = in.pos();
  const uint32_t stored = in.u32("section CRC");
  const uint32_t crc = util::crc32_update(util::crc32_update(0, frame), payload);
  if (crc != stored) {
    in.fail_at(crc_offset, "CRC-32 of section \"" + tag_name(tag) + "\" does not match (corrupt file)");
  }
  return {payload_offset, payload};
}

}  // namespace

void save_map(const ThermalVoxelMap& map, const std::string& path) {
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  try {
    FileWriter file(tmp);
    std::vector<uint8_t> b;
    for (const char m : kMagic) b.push_back(static_cast<uint8_t>(m));
    b.push_back(0);
    put_u16(b, kMapFileVersion);
    put_u32(b, kSectionCount);
    put_u32(b, util::crc32_update(0, b));
    file.write(b);

    const FusionConfig& c = map.config();
    b.clear();
    put_f64(b, c.voxel_size_m);
    put_f64(b, c.stationary_voxel_size_m);
    put_f64(b, c.tile_size_m);
    put_u64(b, c.max_voxels);
    put_u64(b, map.refused());
    put_u64(b, map.invalid());
    SectionWriter conf(file, kTagConfig, b.size());
    conf.write(b);
    conf.finish();

    b.clear();
    put_u32(b, static_cast<uint32_t>(map.sessions().size()));
    put_u32(b, map.current_session());
    for (const std::string& s : map.sessions()) {
      put_u32(b, static_cast<uint32_t>(s.size()));
      b.insert(b.end(), s.begin(), s.end());
    }
    SectionWriter sess(file, kTagSessions, b.size());
    sess.write(b);
    sess.finish();

    b.clear();
    std::vector<std::size_t> counts;
    uint32_t tiles = 0;
    map.visit_stored(
        [&](const ThermalVoxelMap::StoredTile& t, std::span<const ThermalVoxelMap::StoredVoxel* const> v) {
          put_i32(b, t.key.ix);
          put_i32(b, t.key.iy);
          put_i32(b, t.key.iz);
          put_u64(b, t.revision);
          put_i64(b, t.stamp_ns);
          put_u32(b, static_cast<uint32_t>(v.size()));
          counts.push_back(v.size());
          ++tiles;
        });
    std::vector<uint8_t> tile_payload;
    put_u32(tile_payload, tiles);
    tile_payload.insert(tile_payload.end(), b.begin(), b.end());
    SectionWriter tile_section(file, kTagTiles, tile_payload.size());
    tile_section.write(tile_payload);
    tile_section.finish();

    std::size_t voxels = 0;
    for (const std::size_t n : counts) voxels += n;
    SectionWriter voxel_section(file, kTagVoxels, static_cast<uint64_t>(voxels) * kVoxelRecordBytes);
    b.clear();
    constexpr std::size_t kChunkBytes = 1u << 20;
    map.visit_stored(
        [&](const ThermalVoxelMap::StoredTile&, std::span<const ThermalVoxelMap::StoredVoxel* const> v) {
          for (const ThermalVoxelMap::StoredVoxel* p : v) {
            put_u64(b, p->key);
            for (int i = 0; i < 3; ++i) put_f32(b, p->offset_m[i]);
            put_f32(b, p->weight_sum);
            put_f32(b, p->mean_c);
            put_f32(b, p->m2);
            put_f32(b, p->min_c);
            put_f32(b, p->max_c);
            put_u32(b, p->observations);
            put_u32(b, p->session_index);
            put_i64(b, p->first_ns);
            put_i64(b, p->last_ns);
            if (b.size() >= kChunkBytes) {
              voxel_section.write(b);
              b.clear();
            }
          }
        });
    voxel_section.write(b);
    voxel_section.finish();
    file.finish();
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw std::runtime_error("save_map: " + path + ": cannot rename " + tmp + " over it (" + ec.message() +
                             ")");
  }
}

ThermalVoxelMap load_map_from_bytes(std::span<const uint8_t> bytes, const std::string& source_name) {
  Reader in(bytes, source_name);
  const std::size_t magic_bytes = std::min(bytes.size(), kMagic.size());
  if (bytes.empty() || std::memcmp(bytes.data(), kMagic.data(), magic_bytes) != 0) {
    in.fail_at(0, "not a thermal map file (no \"TLMAP\" magic)");
  }
  const std::span<const uint8_t> header = in.take(kHeaderSize, "file header");
  Reader h(header, source_name);
  h.take(kMagic.size() + 1, "magic");
  const uint16_t version = h.u16("version");
  const uint32_t sections = h.u32("section count");
  const uint32_t stored_crc = h.u32("header CRC");
  if (util::crc32_update(0, header.first(12)) != stored_crc)
    in.fail_at(12, "CRC-32 of the file header does not match");
  if (version != kMapFileVersion) {
    in.fail_at(6, "format version " + std::to_string(version) + ", this reader knows version " +
                      std::to_string(kMapFileVersion));
  }
  if (sections != kSectionCount || header[5] != 0) {
    in.fail_at(8, std::to_string(sections) + " sections, expected " + std::to_string(kSectionCount));
  }

  // CONF
  const Section conf = read_section(in, kTagConfig);
  if (conf.payload.size() != kConfigBytes) {
    in.fail_at(conf.payload_offset, "configuration of " + std::to_string(conf.payload.size()) +
                                        " bytes, expected " + std::to_string(kConfigBytes));
  }
  Reader c(conf.payload, source_name);
  FusionConfig config;
  config.voxel_size_m = c.f64("voxel_size_m");
  config.stationary_voxel_size_m = c.f64("stationary_voxel_size_m");
  config.tile_size_m = c.f64("tile_size_m");
  const uint64_t max_voxels = c.u64("max_voxels");
  config.max_voxels = static_cast<std::size_t>(max_voxels);
  const uint64_t refused = c.u64("refused");
  const uint64_t invalid = c.u64("invalid");
  std::optional<ThermalVoxelMap> built;
  try {
    built.emplace(config);
  } catch (const std::invalid_argument& e) {
    in.fail_at(conf.payload_offset, std::string("configuration: ") + e.what());
  }
  ThermalVoxelMap& map = *built;
  map.restore_counters(refused, invalid);

  // SESS
  const Section sess = read_section(in, kTagSessions);
  Reader s(sess.payload, source_name);
  const uint32_t session_count = s.u32("session count");
  const uint32_t current = s.u32("current session");
  // Each session takes at least its 4-byte length: a count beyond that is a lie, refused before allocating.
  if (session_count == 0 || session_count > s.remaining() / 4) {
    in.fail_at(sess.payload_offset, std::to_string(session_count) + " sessions in a section of " +
                                        std::to_string(sess.payload.size()) + " bytes");
  }
  std::vector<std::string> names;
  names.reserve(session_count);
  for (uint32_t i = 0; i < session_count; ++i) {
    const std::size_t at = sess.payload_offset + s.pos();
    const uint32_t length = s.u32("session name length");
    if (length > s.remaining())
      in.fail_at(at, "session name of " + std::to_string(length) + " bytes overruns its section");
    const auto name = s.take(length, "session name");
    names.emplace_back(reinterpret_cast<const char*>(name.data()), name.size());
  }
  if (s.remaining() != 0) in.fail_at(sess.payload_offset + s.pos(), "bytes after the last session");
  try {
    map.restore_sessions(std::move(names), current);
  } catch (const std::invalid_argument& e) {
    in.fail_at(sess.payload_offset, std::string("sessions: ") + e.what());
  }

  // TILE
  const Section tile_section = read_section(in, kTagTiles);
  Reader t(tile_section.payload, source_name);
  const uint32_t tile_count = t.u32("tile count");
  if (t.remaining() != static_cast<uint64_t>(tile_count) * kTileRecordBytes) {
    in.fail_at(tile_section.payload_offset, std::to_string(tile_count) + " tiles need " +
                                                std::to_string(uint64_t{tile_count} * kTileRecordBytes) +
                                                " bytes, the section holds " + std::to_string(t.remaining()));
  }
  struct TileEntry {
    ThermalVoxelMap::StoredTile tile;
    uint32_t voxels;
    std::size_t offset;
  };
  std::vector<TileEntry> tiles(tile_count);
  uint64_t total_voxels = 0;
  for (TileEntry& e : tiles) {
    e.offset = tile_section.payload_offset + t.pos();
    e.tile.key.ix = t.i32("tile ix");
    e.tile.key.iy = t.i32("tile iy");
    e.tile.key.iz = t.i32("tile iz");
    e.tile.revision = t.u64("tile revision");
    e.tile.stamp_ns = t.i64("tile stamp");
    e.voxels = t.u32("tile voxel count");
    total_voxels += e.voxels;
  }

  // VOXL
  const Section voxel_section = read_section(in, kTagVoxels);
  if (voxel_section.payload.size() != total_voxels * kVoxelRecordBytes) {
    in.fail_at(voxel_section.payload_offset, "the tiles hold " + std::to_string(total_voxels) + " voxels (" +
                                                 std::to_string(total_voxels * kVoxelRecordBytes) +
                                                 " bytes), the section " +
                                                 std::to_string(voxel_section.payload.size()) + " bytes");
  }
  if (in.remaining() != 0)
    in.fail_at(in.pos(), std::to_string(in.remaining()) + " bytes after the last section");
  Reader v(voxel_section.payload, source_name);
  std::vector<ThermalVoxelMap::StoredVoxel> voxels;
  for (const TileEntry& e : tiles) {
    const std::size_t first_voxel_offset = voxel_section.payload_offset + v.pos();
    voxels.resize(e.voxels);
    for (ThermalVoxelMap::StoredVoxel& x : voxels) {
      x.key = v.u64("voxel key");
      for (int i = 0; i < 3; ++i) x.offset_m[i] = v.f32("voxel offset");
      x.weight_sum = v.f32("voxel weight");
      x.mean_c = v.f32("voxel mean");
      x.m2 = v.f32("voxel S");
      x.min_c = v.f32("voxel min");
      x.max_c = v.f32("voxel max");
      x.observations = v.u32("voxel observations");
      x.session_index = v.u32("voxel session");
      x.first_ns = v.i64("voxel first_ns");
      x.last_ns = v.i64("voxel last_ns");
    }
    try {
      map.restore_tile(e.tile, voxels);
    } catch (const std::invalid_argument& err) {
      in.fail_at(e.offset, "tile (" + std::to_string(e.tile.key.ix) + ", " + std::to_string(e.tile.key.iy) +
                               ", " + std::to_string(e.tile.key.iz) + ") with voxels from offset " +
                               std::to_string(first_voxel_offset) + ": " + err.what());
    }
  }
  return std::move(*built);
}

ThermalVoxelMap load_map(const std::string& path) {
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  if (!file) throw std::runtime_error(path + ": cannot open the thermal map file");
  const std::streamoff size = file.tellg();
  if (size < 0) throw std::runtime_error(path + ": cannot read the thermal map file");
  std::vector<uint8_t> bytes(static_cast<std::size_t>(size));
  file.seekg(0);
  if (!file.read(reinterpret_cast<char*>(bytes.data()), size)) {
    throw std::runtime_error(path + ": cannot read the thermal map file");
  }
  return load_map_from_bytes(bytes, path);
}

}  // namespace thermolio::fusion
