// The per-pixel kernel's plain data: uniforms (shared by every ISA) and the varying layout
// that the vertex stage (render.cpp) writes and the kernel reads. The kernel itself is
// lighting/src/perpixel/kernel_body.inl, compiled once per ISA and per compiled variant.
//
// Spaces: texel_matrix and reference evaluate in eye space (positions, light vectors and
// T, B, N rows in eye coordinates); surface_local evaluates in the tangent frame of the
// vertex (l_tangent, v_tangent), with only light colours as uniforms.
#ifndef PIXLIT_LIGHTING_PERPIXEL_H
#define PIXLIT_LIGHTING_PERPIXEL_H

#include <cstdint>

#include "pixlit/lighting/combiners.h"
#include "pixlit/lighting/cube_map.h"
#include "pixlit/lighting/variant.h"

namespace pixlit {
namespace lighting {

// trilinear: GL LINEAR_MIPMAP_LINEAR (LINEAR magnification) on the float rungs and the
// reference, from the uv derivatives the raster delivers; textures without a chain, and the
// register-combiner rungs (their fetch is the GeForce2's bilinear), read it as bilinear.
enum class TexFilter : std::uint8_t { nearest, bilinear, trilinear };

// sampling.h's kMaxMipLevels (render.cpp asserts they agree): 8192 -> 1.
inline constexpr std::int32_t kKernelMaxMipLevels = 14;

// A texture as the kernel reads it: RGBA8 texels packed little-endian in uint32 (R in bits
// 0-7), wrapped (GL_REPEAT) in both directions.
struct KernelTexture {
    const std::uint32_t* texels = nullptr;
    std::int32_t width = 0;
    std::int32_t height = 0;
    std::int32_t stride_texels = 0;
};

// A texture's sizes as the float kernels' fetches read them, formed once per draw by the
// kernel (prepare()): each is then one broadcast from memory a block, where the texture's
// fields took a load and a conversion, a product or a subtraction on every block (the colour
// stores may alias the uniforms, so GCC keeps nothing across blocks).
struct KernelTexDims {
    float width_f = 0.0f, height_f = 0.0f;   // width, height as floats (exact below 2^24)
    std::int32_t width = 0, height = 0, stride_texels = 0;
    std::int32_t last_x = 0, last_y = 0;     // width - 1, height - 1
    std::int32_t row_end = 0;                // height * stride_texels (mod 2^32)
    // (height - 1) * stride_texels + width: one past the last texel that a texture view's
    // buffer must hold (its last row may end at the row's last texel). Exact, as the
    // gathers' int32 indices are, while that count is below 2^31.
    std::int32_t texel_end = 0;
};

// A texture and its mip chain as the kernel reads it: level[0] is the texture itself, level i
// is max(1, size >> i) per axis (sampling.h's build_mip_chain); count 1: no chain.
struct KernelMips {
    KernelTexture level[kKernelMaxMipLevels];
    std::int32_t count = 0;
};

struct KernelLight {
    float position_eye[4] = {0, 0, 1, 0};   // w = 0: xyz is the unit direction to the light
    float spot_direction_eye[3] = {0, 0, -1};
    float cos_cutoff = -1.0f;                // -1: no spot (cutoff 180)
    float spot_exponent = 0.0f;
    std::int32_t spot_exponent_int = 0;      // set by the kernel: spot_exponent if an integer 1..128
    float k0 = 1.0f, k1 = 0.0f, k2 = 0.0f;
    float ambient[3] = {0, 0, 0};            // a_cm * a_cl (material times light)
    float diffuse[3] = {0, 0, 0};            // d_cm * d_cl
    float specular[3] = {0, 0, 0};           // s_cm * s_cl
    std::int32_t rc_ambient[3] = {0, 0, 0};  // the same as unsigned Rc9 (0..255, clamped)
    std::int32_t rc_diffuse[3] = {0, 0, 0};
    std::int32_t rc_specular[3] = {0, 0, 0};
};

// Varying slots (float indices into FragmentBlock::v); -1 when the variant has none.
struct VaryingLayout {
    std::int32_t count = 0;
    std::int32_t uv = -1;                                  // 2
    std::int32_t view = -1;                                // 3: v_tangent (surface-local)
    // 3 each: surface-local l_tangent, unit per vertex; texel-space dots (detail::texel_dots) the
    // dots of the eye-space frame rows T, B, N with the light's direction.
    std::int32_t light[kMaxPerPixelLights] = {-1, -1, -1};
    std::int32_t half[kMaxPerPixelLights] = {-1, -1, -1};  // 3 each: the rows' dots with H (detail::texel_dots)
    std::int32_t atten[kMaxPerPixelLights] = {-1, -1, -1}; // 1 each: att * spot per vertex
    std::int32_t position = -1;                            // 3: p_eye (texel matrix, reference)
    std::int32_t frame = -1;                               // 9: t_eye, b_eye, n_eye rows
    std::int32_t primary = -1;                             // 3: per-vertex colours
    std::int32_t secondary = -1;                           // 3
};

// The first slot of uv in each path's layout (after the two colours on the per-vertex
// path): render.cpp places uv there, and the trilinear kernels ask the raster for
// derivatives of the slots up to uv only.
constexpr std::int32_t uv_slot(Path p) noexcept { return p == Path::per_vertex ? 6 : 0; }

struct KernelUniforms {
    VaryingLayout layout;
    std::int32_t light_count = 0;
    KernelLight light[kMaxPerPixelLights];
    float base[3] = {0, 0, 0};     // e_cm + a_cm * a_cs
    float alpha = 1.0f;            // d_cm.a
    float alpha_clamped = 1.0f;    // set by the kernel: clamp01(alpha) by the lane operations
    float shininess = 0.0f;
    std::int32_t shininess_int = 0;   // set by the kernel: shininess if an integer 1..128, else 0
    // Set by the kernel for lights whose half vector is a per-draw constant (directional
    // light, infinite viewer, texel matrix): H in eye space.
    float half_eye[kMaxPerPixelLights][3] = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    float self_shadow_scale = 8.0f;   // s = clamp(scale * L . n_geometric, 0, 1)
    std::int32_t rc_base[3] = {0, 0, 0};
    std::int32_t rc_alpha = 255;
    std::int32_t rc_exponent = 1;  // round(shininess), clamped to [1, 128]
    rc::CombinerBudget budget = rc::CombinerBudget::unlimited;
    KernelTexture normal_map;      // tangent-space normals, n * 0.5 + 0.5 in RGB
    KernelTexture base_texture;
    KernelMips normal_map_mips;    // level[0] == normal_map
    KernelMips base_texture_mips;  // level[0] == base_texture
    // Set by the kernel: the dims of normal_map and base_texture (also their mips' level 0).
    KernelTexDims normal_map_dims, base_texture_dims;
    TexFilter filter = TexFilter::bilinear;
    const std::uint8_t* cube_texels = nullptr;   // cube_map.h RGB8 layout
    std::int32_t cube_size = 0;
    cube::Filter cube_filter = cube::Filter::bilinear;
};

}  // namespace lighting
}  // namespace pixlit

#endif
