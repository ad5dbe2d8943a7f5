// Texture sampling: nearest and bilinear, repeat and clamp, float UVs and integer-only
// fixed-point UVs, mipmap chains (box filter, built into caller memory) and level selection.
// Texel centres sit at ((x + 0.5) / width, (y + 0.5) / height) (OpenGL); v selects the row.
//
// Float path (sample): channels in [0, 1] (byte / 255), exact bilinear weights.
//   UV reduction: repeat uses f = u - floor(u) (exact for |u| >= 1; any finite u, 1e6 or
//   -1e6 included), clamp uses clamp(u, 0, 1); NaN and +-Inf read as 0.
//   Error against a double-precision evaluation of the same formula at the same float UV:
//   <= (size * 2^-24 + 2^-22) per channel (the rounding of f * size), i.e. <= 5e-4 for an
//   8192-texel axis, <= 2e-6 for 16 texels; measured in tests.
// Fixed path (sample_fx): UVs in Q16_16, channels as bytes; integers only, the same bits on
//   every target. Repeat takes the low 16 bits (any int32 UV wraps, no overflow), clamp
//   clamps to [0, 1]. Bilinear weights are the 8 bits below the texel coordinate's binary
//   point, truncated (as the GPUs of the time), and the blend rounds to nearest, ties up.
// Where the two agree:
//   nearest: identical texels whenever u and v are multiples of 2^-16 and size * 2^16 < 2^24
//   (sizes <= 256), because every product is then exact in float; tested.
//   bilinear: |255 * float - fixed| <= 2.5 (weight truncation: < 1/256 per axis times a
//   channel step of at most 255, plus 1/2 for rounding); tested.
#ifndef PIXLIT_LIGHTING_SAMPLING_H
#define PIXLIT_LIGHTING_SAMPLING_H

#include <cstddef>
#include <cstdint>

#include <glm/vec4.hpp>

#include "pixlit/core/fixed.h"
#include "pixlit/core/status.h"
#include "pixlit/core/texture.h"

namespace pixlit {

enum class TextureFilter : std::uint8_t { nearest, bilinear };
enum class TextureWrap : std::uint8_t { repeat, clamp };
enum class MipFilter : std::uint8_t {
    none,      // always level 0
    nearest,   // the level nearest to the lod (round half up), clamped to the chain
    linear,    // blend the two levels around the lod (trilinear with bilinear filtering)
};

struct Sampler {
    TextureFilter filter = TextureFilter::bilinear;
    TextureWrap wrap_u = TextureWrap::repeat;
    TextureWrap wrap_v = TextureWrap::repeat;
    MipFilter mip = MipFilter::none;
};

// Texture coordinates of the integer-only path: 1.0 = 65536.
using TexCoordFx = Q16_16;

// The caller validated t (validate(t) == ok): samplers do not re-check per sample. For rg8
// textures the blue channel is the reconstructed z (byte-exact for nearest, from the filtered
// x and y for bilinear).
glm::vec4 sample(const TextureView& t, const Sampler& s, float u, float v) noexcept;
Texel8 sample_fx(const TextureView& t, const Sampler& s, TexCoordFx u, TexCoordFx v) noexcept;

// ---- mipmaps -------------------------------------------------------------------------------

// 8192 -> 1 is 14 levels.
inline constexpr std::int32_t kMaxMipLevels = 14;
static_assert((1 << (kMaxMipLevels - 1)) == kMaxTextureDimension, "one level per halving");

enum class MipContent : std::uint8_t {
    color,        // channels averaged independently
    normal_map,   // n * 0.5 + 0.5 texels: decoded, averaged, renormalised, encoded per level
                  // (alpha averaged as a colour)
};

struct MipChain {
    TextureView levels[kMaxMipLevels];
    std::int32_t level_count = 0;
};

// Levels down to 1 x 1: floor(log2(max(width, height))) + 1; level i has size
// max(1, floor(size / 2^i)) per axis (as OpenGL).
std::int32_t mip_level_count(std::int32_t width, std::int32_t height) noexcept;
// Bytes that build_mip_chain() needs for levels 1.. (level 0 is the caller's texture), each
// level tightly packed and starting at a multiple of 4 bytes from the start of the memory.
std::size_t mip_chain_bytes(std::int32_t width, std::int32_t height, TextureFormat f) noexcept;

// Box filter: each texel of level i+1 is the area-weighted average of the level-i texels its
// footprint covers (2 x 2 for even sizes; 2 or 3 texels, with fractional weights at the
// footprint's ends, along an odd axis), rounded to nearest. `memory` must be 4-byte aligned.
// Errors: validate(base) failures; null_pointer (memory, out); buffer_too_small (bytes <
// mip_chain_bytes); misaligned (memory not 4-byte aligned); unsupported_format (normal_map
// content in l8 or rgb565).
Status build_mip_chain(const TextureView& base, void* memory, std::size_t bytes,
                       MipContent content, MipChain* out) noexcept;

// Level of detail from the raster's UV derivatives per pixel (OpenGL 3.8.9):
// lod = log2(max(|(du/dx, dv/dx) * size|, |(du/dy, dv/dy) * size|)) with size = level 0's
// (width, height). <= 0 magnifies (level 0). Non-finite or zero derivatives give 0; the
// result is clamped to [-32, 32]; derivatives whose squares underflow count as zero.
float mip_lod(std::int32_t width, std::int32_t height, float dudx, float dvdx, float dudy,
              float dvdy) noexcept;

// s.mip selects how lod picks levels (see MipFilter). chain.level_count >= 1.
glm::vec4 sample_mip(const MipChain& chain, const Sampler& s, float u, float v,
                     float lod) noexcept;
// The level sample_mip uses for MipFilter::nearest.
std::int32_t nearest_mip_level(const MipChain& chain, float lod) noexcept;

}  // namespace pixlit

#endif
