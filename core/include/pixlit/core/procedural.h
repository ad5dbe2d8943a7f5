// Deterministic procedural height and normal maps (bricks, bumps, value noise) for demos and
// tests. Every pattern is periodic with period 1 in u and v, so the maps tile; a pattern is a
// pure function of (spec, u, v) computed with +, -, *, / and sqrt only (IEEE-exact in every
// build because -ffp-contract=off), so a seed gives the same bytes on every target.
#ifndef PIXLIT_CORE_PROCEDURAL_H
#define PIXLIT_CORE_PROCEDURAL_H

#include <cstdint>

#include "pixlit/core/status.h"
#include "pixlit/core/texture.h"

namespace pixlit {

enum class ProceduralPattern : std::uint8_t {
    bricks,   // running bond: cells_x bricks per row, cells_y rows, odd rows shifted by half
    bumps,    // a cells_x x cells_y grid of hemispherical bumps
    noise,    // tileable value noise: cells_x x cells_y lattice, doubling per octave
};

struct ProceduralSpec {
    ProceduralPattern pattern = ProceduralPattern::bricks;
    std::int32_t cells_x = 4;   // 1..1024
    std::int32_t cells_y = 8;   // 1..1024
    // bricks: mortar width as a fraction of a brick's height (0, 0.5]; the brick face rises
    //         from the mortar over another such width (a bevel).
    // bumps:  bump radius as a fraction of a cell (0, 0.5].
    // noise:  persistence, the amplitude ratio from one octave to the next (0, 1].
    float feature = 0.15f;
    std::int32_t octaves = 4;   // noise only: 1..12
    std::uint32_t seed = 1;     // noise only
};

// ok, or invalid_size (cells or octaves out of range), invalid_value (feature out of range),
// non_finite, unsupported_format (unknown pattern).
Status validate(const ProceduralSpec& spec) noexcept;

// Height in [0, 1] at (u, v); u and v are reduced modulo 1 (non-finite reads as 0).
float procedural_height(const ProceduralSpec& spec, float u, float v) noexcept;

// Height map: each texel (x, y) gets round(255 * height at its centre) in every channel it has
// (store_texel semantics; l8 is the usual format). Errors: validate() failures of spec or out.
Status generate_height_map(const ProceduralSpec& spec, const MutableTextureView& out) noexcept;

// Normal map n * 0.5 + 0.5 of the same height function: slopes by central differences one
// texel apart on the continuous height (not on quantised bytes), so the map has no
// quantisation terraces; n = normalise(-bump_scale * dh/dx, -bump_scale * dh/dy, 1) as
// normal_map_from_height() in lighting/normal_map.h, bump_scale in texel widths per unit
// height. out: rgb8, rgba8 or rg8. Errors: validate() failures; unsupported_format (other
// formats); non_finite (bump_scale).
Status generate_normal_map(const ProceduralSpec& spec, float bump_scale,
                           const MutableTextureView& out) noexcept;

}  // namespace pixlit

#endif
