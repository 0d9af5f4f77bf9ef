#pragma once
// Little-endian loads, stores and appends: the one place our binary formats turn integers and floats into
// bytes and back (MCAP, the Livox SDK1 protocol, the cloud container, the thermal map file). Works on
// buffers of std::byte, unsigned char or std::uint8_t. Loads and stores take a pointer the caller has
// already bounds-checked against the buffer it came from; the bounds-checked readers of each format
// (mcap::ByteReader, livox::BodyReader, ...) check, then call these.
//
// Byte by byte with shifts: independent of the host's byte order and alignment, and compiled to one move
// on a little-endian host.
#include <bit>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace thermolio::util {

template <typename B>
concept ByteLike = std::same_as<std::remove_const_t<B>, std::byte> || std::same_as < std::remove_const_t<B>,
unsigned char > || std::same_as<std::remove_const_t<B>, char>;

template <std::unsigned_integral U, ByteLike B>
constexpr U load_le(const B* p) noexcept {
  U v = 0;
  for (std::size_t i = 0; i < sizeof(U); ++i)
    v |= static_cast<U>(static_cast<U>(static_cast<std::uint8_t>(p[i])) << (8 * i));
  return v;
}

template <std::unsigned_integral U, ByteLike B>
constexpr void store_le(B* p, U v) noexcept {
  for (std::size_t i = 0; i < sizeof(U); ++i) p[i] = static_cast<B>(static_cast<std::uint8_t>(v >> (8 * i)));
}

template <std::unsigned_integral U, ByteLike B>
void append_le(std::vector<B>& out, U v) {
  for (std::size_t i = 0; i < sizeof(U); ++i)
    out.push_back(static_cast<B>(static_cast<std::uint8_t>(v >> (8 * i))));
}

// Named forms for the fixed-width types the formats use.
template <ByteLike B>
constexpr std::uint8_t load_u8(const B* p) noexcept {
  return static_cast<std::uint8_t>(*p);
}
template <ByteLike B>
constexpr std::uint16_t load_u16_le(const B* p) noexcept {
  return load_le<std::uint16_t>(p);
}
template <ByteLike B>
constexpr std::uint32_t load_u32_le(const B* p) noexcept {
  return load_le<std::uint32_t>(p);
}
template <ByteLike B>
constexpr std::uint64_t load_u64_le(const B* p) noexcept {
  return load_le<std::uint64_t>(p);
}
template <ByteLike B>
constexpr std::int32_t load_i32_le(const B* p) noexcept {
  return static_cast<std::int32_t>(load_le<std::uint32_t>(p));
}
template <ByteLike B>
constexpr std::int64_t load_i64_le(const B* p) noexcept {
  return static_cast<std::int64_t>(load_le<std::uint64_t>(p));
}
template <ByteLike B>
constexpr float load_f32_le(const B* p) noexcept {
  return std::bit_cast<float>(load_le<std::uint32_t>(p));
}
template <ByteLike B>
constexpr double load_f64_le(const B* p) noexcept {
  return std::bit_cast<double>(load_le<std::uint64_t>(p));
}

template <ByteLike B>
constexpr void store_u16_le(B* p, std::uint16_t v) noexcept {
  store_le(p, v);
}
template <ByteLike B>
constexpr void store_u32_le(B* p, std::uint32_t v) noexcept {
  store_le(p, v);
}
template <ByteLike B>
constexpr void store_u64_le(B* p, std::uint64_t v) noexcept {
  store_le(p, v);
}

template <ByteLike B>
void append_u8(std::vector<B>& out, std::uint8_t v) {
  out.push_back(static_cast<B>(v));
}
template <ByteLike B>
void append_u16_le(std::vector<B>& out, std::uint16_t v) {
  append_le(out, v);
}
template <ByteLike B>
void append_u32_le(std::vector<B>& out, std::uint32_t v) {
  append_le(out, v);
}
template <ByteLike B>
void append_u64_le(std::vector<B>& out, std::uint64_t v) {
  append_le(out, v);
}
template <ByteLike B>
void append_i32_le(std::vector<B>& out, std::int32_t v) {
  append_le(out, static_cast<std::uint32_t>(v));
}
template <ByteLike B>
void append_i64_le(std::vector<B>& out, std::int64_t v) {
  append_le(out, static_cast<std::uint64_t>(v));
}
template <ByteLike B>
void append_f32_le(std::vector<B>& out, float v) {
  append_le(out, std::bit_cast<std::uint32_t>(v));
}
template <ByteLike B>
void append_f64_le(std::vector<B>& out, double v) {
  append_le(out, std::bit_cast<std::uint64_t>(v));
}

}  // namespace thermolio::util
