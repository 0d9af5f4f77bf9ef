#pragma once
// The structural classes `thermolio-analyze segment` sorts a thermal voxel map into. The names are the ones
// the simulator's scenes use for their truth (sim/scenes/README.md, key `component`), so a score compares
// strings; the two lists are kept equal by hand (the analysis does not link the simulator).
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace thermolio::analyze::segment {

enum class SurfaceClass : uint8_t {
  kOther,    // none of the others (lamp posts, planters, trees, clutter)
  kGround,   // the terrain the structure stands on
  kDeck,     // a large elevated slab (a bridge deck)
  kWall,     // facades, wings, the brick jambs round the openings
  kColumn,   // columns and piers: tall, compact, carrying a slab
  kStair,    // a flight of steps (or a steep slab) with its landing
  kRamp,     // a gentle slope from the ground up (1:20 .. 1:6)
  kWindow,   // glazing in a wall (windows, glass doors)
  kRailing,  // thin bars along the edge of a deck
  kCanopy,   // a small overhead slab in front of a wall
};

inline constexpr std::size_t kSurfaceClassCount = 10;

inline constexpr std::array<std::string_view, kSurfaceClassCount> kSurfaceClassNames{
    "other", "ground", "deck", "wall", "column", "stair", "ramp", "window", "railing", "canopy"};

inline constexpr std::string_view surface_class_name(SurfaceClass c) {
  return kSurfaceClassNames[static_cast<std::size_t>(c)];
}

// The class of a name (exactly as kSurfaceClassNames spells it), nullopt for any other text.
inline std::optional<SurfaceClass> parse_surface_class(std::string_view name) {
  for (std::size_t i = 0; i < kSurfaceClassCount; ++i)
    if (kSurfaceClassNames[i] == name) return static_cast<SurfaceClass>(i);
  return std::nullopt;
}

}  // namespace thermolio::analyze::segment
