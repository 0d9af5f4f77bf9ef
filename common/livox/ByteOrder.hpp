#pragma once
// The byte buffers of the wire formats, and the little-endian loads and stores on them (the protocol is
// little-endian throughout): the project's one set, common/util/LittleEndian.hpp. Loads take a pointer the
// caller has already bounds-checked against the span it came from.
#include <cstddef>
#include <span>
#include <vector>

#include "common/util/LittleEndian.hpp"

namespace thermolio::livox {

using ByteSpan = std::span<const std::byte>;
using Bytes = std::vector<std::byte>;

using util::append_f32_le;
using util::append_i32_le;
using util::append_u16_le;
using util::append_u32_le;
using util::append_u64_le;
using util::append_u8;
using util::load_f32_le;
using util::load_i32_le;
using util::load_u16_le;
using util::load_u32_le;
using util::load_u64_le;
using util::load_u8;
using util::store_u16_le;

}  // namespace thermolio::livox
