// Normalization cube map emulation (GeForce2): a direction selects a cube face by its major
// axis, the face texel holds the unit vector of its centre direction in RGB8.
//
// Encoding: byte = round(127.5 + 127.5 * v), decoded as v = (2 * byte - 255) / 255. This is
// exactly the combiners' expand_normal mapping, so a cube-map texel feeds the register
// combiners without bias; the price is that 0 is not representable (+-1/255), which costs
// less than the +-0.5 LSB asymmetry of "128 + 127 v" under expand_normal.
// Faces are 8..256 texels square (any size in that range), stored face after face in GL
// order (+X, -X, +Y, -Y, +Z, -Z), rows of N texels of 3 bytes, into memory the caller owns:
// cube_map_bytes(256) = 1179648 bytes.
//
// Seams and corners: every face is sampled with clamp-to-edge (as GeForce2 did before
// seamless cube maps), so a lookup never reads another face; because each texel holds the
// exact direction of its own centre, the outer half texel of a face costs no more than a
// nearest lookup there. Degenerate directions (zero length, NaN) select +X centre.
//
// Maximum angular error of the decoded vector against the exact direction, measured by
// cube_map_test over 2e6 random directions plus the cube's edges and corners (per face size
// 8/16/32/64/128/256): see kCubeMapMaxAngleDeg; the table is in docs/per-pixel.md.
#ifndef PIXLIT_LIGHTING_CUBE_MAP_H
#define PIXLIT_LIGHTING_CUBE_MAP_H

#include <cstddef>
#include <cstdint>

#include "pixlit/core/status.h"

namespace pixlit {
namespace lighting {
namespace cube {

enum class Face : std::uint8_t { pos_x = 0, neg_x, pos_y, neg_y, pos_z, neg_z };

inline constexpr std::int32_t kMinFaceSize = 8;
inline constexpr std::int32_t kMaxFaceSize = 256;

constexpr std::size_t cube_map_bytes(std::int32_t face_size) noexcept {
    return 6u * static_cast<std::size_t>(face_size) * static_cast<std::size_t>(face_size) * 3u;
}

enum class Filter : std::uint8_t { nearest, bilinear };

// Measured maximum angular error in degrees, [log2(N) - 3][filter]; asserted by the test.
inline constexpr float kCubeMapMaxAngleDeg[6][2] = {
    // measured: 9.88/4.20, 5.23/2.40, 2.81/1.42, 1.56/0.89, 0.94/0.63, 0.61/0.62. Bilinear
    // stops improving at N=128: the 8-bit encoding (+-1/255 per component) dominates there.
    {9.9f, 4.25f}, {5.25f, 2.45f}, {2.85f, 1.45f}, {1.6f, 0.9f}, {0.95f, 0.65f}, {0.65f, 0.65f},
};

struct FaceCoord {
    Face face = Face::pos_x;
    float s = 0.5f;   // [0, 1] across the face, GL's s = (sc / |ma| + 1) / 2
    float t = 0.5f;
};

// Face selection by major axis with GL's table (ties go to x, then y, as hardware did):
//   +X: sc = -rz, tc = -ry     -X: sc = +rz, tc = -ry
//   +Y: sc = +rx, tc = +rz     -Y: sc = +rx, tc = -rz
//   +Z: sc = +rx, tc = -ry     -Z: sc = -rx, tc = -ry
inline FaceCoord select_face(float rx, float ry, float rz) noexcept {
    const float ax = rx < 0 ? -rx : rx;
    const float ay = ry < 0 ? -ry : ry;
    const float az = rz < 0 ? -rz : rz;
    FaceCoord fc;
    float sc, tc, ma;
    if (ax >= ay && ax >= az) {
        fc.face = rx >= 0 ? Face::pos_x : Face::neg_x;
        sc = rx >= 0 ? -rz : rz;
        tc = -ry;
        ma = ax;
    } else if (ay >= az) {
        fc.face = ry >= 0 ? Face::pos_y : Face::neg_y;
        sc = rx;
        tc = ry >= 0 ? rz : -rz;
        ma = ay;
    } else {
        fc.face = rz >= 0 ? Face::pos_z : Face::neg_z;
        sc = rz >= 0 ? rx : -rx;
        tc = -ry;
        ma = az;
    }
    if (!(ma > 0.0f) || !(ma <= 3.4e38f)) return FaceCoord{};   // zero, NaN or Inf
    const float inv = 0.5f / ma;
    fc.s = sc * inv + 0.5f;
    fc.t = tc * inv + 0.5f;
    return fc;
}

// The (unnormalised) direction that hits face `f` at (s, t): the inverse of select_face.
void face_direction(Face f, float s, float t, float out[3]) noexcept;

struct CubeMapView {
    const std::uint8_t* texels = nullptr;
    std::int32_t face_size = 0;
};

// Fills `out` (at least cube_map_bytes(face_size) bytes) with the normalization cube map.
// null_pointer, invalid_size (face size outside [8, 256]) or buffer_too_small.
Status generate_normalization_cube_map(std::uint8_t* out, std::size_t out_bytes,
                                       std::int32_t face_size, CubeMapView* view) noexcept;

constexpr float decode(std::uint8_t b) noexcept {
    return static_cast<float>(2 * static_cast<std::int32_t>(b) - 255) * (1.0f / 255.0f);
}

// Nearest lookup: the texel containing (s, t), clamped to the face.
inline void lookup_nearest(const CubeMapView& m, float rx, float ry, float rz,
                           std::uint8_t rgb[3]) noexcept {
    const FaceCoord fc = select_face(rx, ry, rz);
    const std::int32_t n = m.face_size;
    const float fn = static_cast<float>(n);
    std::int32_t i = static_cast<std::int32_t>(fc.s * fn);
    std::int32_t j = static_cast<std::int32_t>(fc.t * fn);
    i = i < 0 ? 0 : (i > n - 1 ? n - 1 : i);
    j = j < 0 ? 0 : (j > n - 1 ? n - 1 : j);
    const std::uint8_t* p = m.texels +
        ((static_cast<std::size_t>(fc.face) * static_cast<std::size_t>(n) + static_cast<std::size_t>(j)) *
             static_cast<std::size_t>(n) + static_cast<std::size_t>(i)) * 3u;
    rgb[0] = p[0];
    rgb[1] = p[1];
    rgb[2] = p[2];
}

// Bilinear lookup with 8-bit fractional weights (as the texture units had) and
// clamp-to-edge inside the face; the blend is rounded once: (sum + 2^15) >> 16.
inline void lookup_bilinear(const CubeMapView& m, float rx, float ry, float rz,
                            std::uint8_t rgb[3]) noexcept {
    const FaceCoord fc = select_face(rx, ry, rz);
    const std::int32_t n = m.face_size;
    const float fn = static_cast<float>(n);
    // Fixed point with 8 fraction bits; s in [0, 1] so u in [-128, 256 n - 128].
    const std::int32_t u = static_cast<std::int32_t>(fc.s * fn * 256.0f) - 128;
    const std::int32_t v = static_cast<std::int32_t>(fc.t * fn * 256.0f) - 128;
    const std::int32_t i0r = u >> 8, j0r = v >> 8;   // arithmetic shift: floor
    const std::int32_t wu = u & 255, wv = v & 255;
    const auto clampi = [n](std::int32_t k) { return k < 0 ? 0 : (k > n - 1 ? n - 1 : k); };
    const std::int32_t i0 = clampi(i0r), i1 = clampi(i0r + 1);
    const std::int32_t j0 = clampi(j0r), j1 = clampi(j0r + 1);
    const std::size_t face_base = static_cast<std::size_t>(fc.face) * static_cast<std::size_t>(n) *
                                  static_cast<std::size_t>(n);
    const auto at = [&](std::int32_t i, std::int32_t j) {
        return m.texels + (face_base + static_cast<std::size_t>(j) * static_cast<std::size_t>(n) +
                           static_cast<std::size_t>(i)) * 3u;
    };
    const std::uint8_t* p00 = at(i0, j0);
    const std::uint8_t* p10 = at(i1, j0);
    const std::uint8_t* p01 = at(i0, j1);
    const std::uint8_t* p11 = at(i1, j1);
    const std::int32_t w00 = (256 - wu) * (256 - wv), w10 = wu * (256 - wv);
    const std::int32_t w01 = (256 - wu) * wv, w11 = wu * wv;
    for (int c = 0; c < 3; ++c) {
        const std::int32_t sum = p00[c] * w00 + p10[c] * w10 + p01[c] * w01 + p11[c] * w11;
        rgb[c] = static_cast<std::uint8_t>((sum + 32768) >> 16);
    }
}

}  // namespace cube
}  // namespace lighting
}  // namespace pixlit

#endif
