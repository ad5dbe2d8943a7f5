// Colours and their packing into each PixelFormat, clears, and single-pixel access to views.
//
// Memory layout (see pixel_format.h): rgba8888 and bgra8888 are byte orders, identical on
// little- and big-endian hosts; rgb565 is one uint16 in host byte order; rgba_f32 is four
// host-order floats; l8 is one byte. pixlit reads and writes pixels through memcpy-sized
// accesses of those types, so an rgba8888 buffer needs no alignment.
//
// Rounding, all exact (tested exhaustively over their 8-bit domains):
//   float -> 8 bit     round(clamp(v, 0, 1) * 255), ties toward +inf (only v = 0.5 ties);
//                      NaN -> 0
//   8 bit -> float     v / 255 (nearest float)
//   8 -> 5 / 6 bit     round(v * 31 / 255) = (v * 31 + 127) / 255 (no ties exist), and
//                      the same with 63
//   5 / 6 -> 8 bit     round(c * 255 / 31) and round(c * 255 / 63) (not bit replication,
//                      which is off by one for c = 3, 7, 24, 28 and ten 6-bit values)
//   RGB -> l8          (77 R + 150 G + 29 B + 128) >> 8: Rec.601 luma weights in 1/256ths;
//                      within 1 of round(0.299 R + 0.587 G + 0.114 B); l8 -> (L, L, L, 255)
// Formats without alpha (rgb565, l8) drop it on pack and read back alpha = 255.
// Nothing here divides at run time (Cortex-M0+ has no divider).
#ifndef PIXLIT_CORE_COLOR_H
#define PIXLIT_CORE_COLOR_H

#include <cstdint>
#include <cstring>

#include "pixlit/core/fixed.h"
#include "pixlit/core/pixel_format.h"
#include "pixlit/core/status.h"
#include "pixlit/core/view.h"

namespace pixlit {

struct Rgba8 {
    std::uint8_t r = 0, g = 0, b = 0, a = 0;

    friend constexpr bool operator==(Rgba8 x, Rgba8 y) noexcept {
        return x.r == y.r && x.g == y.g && x.b == y.b && x.a == y.a;
    }
    friend constexpr bool operator!=(Rgba8 x, Rgba8 y) noexcept { return !(x == y); }
};

// Linear float colour, unclamped (the reference format).
struct RgbaF {
    float r = 0.0f, g = 0.0f, b = 0.0f, a = 0.0f;
};

// round(clamp(v, 0, 1) * 255), ties up, NaN -> 0: bit-identical to Unorm8::from_float
// (tested), but in 32-bit integers only, from the float's bits: v = m * 2^-s, so
// v * 255 = (255 m) * 2^-s exactly with 255 m < 2^32. No FPU or double arithmetic needed
// (Unorm8::from_float is the constexpr reference; it computes in double).
inline std::uint8_t unorm8_from_float(float v) noexcept {
    std::uint32_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    if ((bits & 0x80000000u) != 0 || bits > 0x7F800000u) return 0;  // negative, -0, NaN
    if (bits >= 0x3F800000u) return 255;                              // >= 1, +Inf
    const std::uint32_t e = bits >> 23;  // biased exponent, 0..126
    const std::uint32_t m = e != 0 ? (bits & 0x7FFFFFu) | 0x800000u : bits & 0x7FFFFFu;
    const std::uint32_t s = e != 0 ? 150u - e : 149u;  // v = m * 2^-s, s >= 24
    if (s > 32u) return 0;  // v * 255 < 2^32 * 2^-33 = 1/2
    const std::uint32_t p = m * 255u;
    if (s == 32u) return static_cast<std::uint8_t>(p >> 31);
    return static_cast<std::uint8_t>((p >> s) + ((p >> (s - 1u)) & 1u));
}
constexpr float unorm8_to_float(std::uint8_t v) noexcept { return Unorm8::from_raw(v).to_float(); }

inline Rgba8 to_rgba8(RgbaF c) noexcept {
    return Rgba8{unorm8_from_float(c.r), unorm8_from_float(c.g), unorm8_from_float(c.b),
                 unorm8_from_float(c.a)};
}
constexpr RgbaF to_rgbaf(Rgba8 c) noexcept {
    return RgbaF{unorm8_to_float(c.r), unorm8_to_float(c.g), unorm8_to_float(c.b),
                 unorm8_to_float(c.a)};
}

// ---- RGB565 ----------------------------------------------------------------------------

// round(v * 31 / 255), round(v * 63 / 255): floor((v * n + 127) / 255) is exact because
// v * n / 255 is never a tie (255 is odd).
constexpr std::uint32_t quantize8_to5(std::uint32_t v) noexcept { return div255_floor(v * 31u + 127u); }
constexpr std::uint32_t quantize8_to6(std::uint32_t v) noexcept { return div255_floor(v * 63u + 127u); }
// round(c * 255 / 31) = floor((255 c + 15) / 31), with x / 31 = (x * 8457) >> 18 exact for
// x <= 7936; likewise x / 63 = (x * 16645) >> 20 for x <= 16128. Both tested exhaustively.
constexpr std::uint32_t expand5_to8(std::uint32_t c) noexcept { return ((c * 255u + 15u) * 8457u) >> 18; }
constexpr std::uint32_t expand6_to8(std::uint32_t c) noexcept { return ((c * 255u + 31u) * 16645u) >> 20; }

constexpr std::uint16_t pack_rgb565(Rgba8 c) noexcept {
    return static_cast<std::uint16_t>((quantize8_to5(c.r) << 11) | (quantize8_to6(c.g) << 5) |
                                      quantize8_to5(c.b));
}
constexpr Rgba8 unpack_rgb565(std::uint16_t p) noexcept {
    return Rgba8{static_cast<std::uint8_t>(expand5_to8((p >> 11) & 31u)),
                 static_cast<std::uint8_t>(expand6_to8((p >> 5) & 63u)),
                 static_cast<std::uint8_t>(expand5_to8(p & 31u)), 255};
}

// 4x4 Bayer index (0..15) at frame coordinates (fx, fy). Keyed to frame, not view,
// coordinates, so a strip or tile dithers exactly like the whole frame.
constexpr std::uint32_t bayer4(std::int32_t fx, std::int32_t fy) noexcept {
    constexpr std::uint8_t m[16] = {0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5};
    return m[((static_cast<std::uint32_t>(fy) & 3u) << 2) | (static_cast<std::uint32_t>(fx) & 3u)];
}

// Ordered dither of one channel to n levels - 1 = 31 or 63: floor((v * n + t) / 255) with
// threshold t = floor((2 b + 1) * 255 / 32) in 7..247 for Bayer index b. 0 and 255 map to 0
// and n exactly; over any aligned 4x4 block the mean output is within 0.032 of a step of
// v * n / 255 (measured over all 256 values: 0.0311 for n = 31, 0.0309 for n = 63).
constexpr std::uint32_t dither_threshold(std::uint32_t b) noexcept { return ((2u * b + 1u) * 255u) >> 5; }

constexpr std::uint16_t pack_rgb565_dither(Rgba8 c, std::int32_t fx, std::int32_t fy) noexcept {
    const std::uint32_t t = dither_threshold(bayer4(fx, fy));
    return static_cast<std::uint16_t>((div255_floor(c.r * 31u + t) << 11) |
                                      (div255_floor(c.g * 63u + t) << 5) |
                                      div255_floor(c.b * 31u + t));
}

// ---- L8 -------------------------------------------------------------------------------

constexpr std::uint8_t luma8(Rgba8 c) noexcept {
    return static_cast<std::uint8_t>((77u * c.r + 150u * c.g + 29u * c.b + 128u) >> 8);
}

// ---- one pixel of any format ---------------------------------------------------------

enum class Dither : std::uint8_t {
    none,     // plain rounding
    ordered,  // 4x4 Bayer, only rgb565 (other formats ignore it: they keep all 8 bits)
};

// Write bytes_per_pixel(f) bytes at dst (no alignment needed). 8-bit formats round as above;
// rgba_f32 stores v / 255. unsupported_format (nothing written) for a bad format value.
Status pack_pixel(PixelFormat f, Rgba8 c, void* dst) noexcept;
// rgba_f32 stores c unchanged; every other format stores pack_pixel(f, to_rgba8(c)).
Status pack_pixel(PixelFormat f, RgbaF c, void* dst) noexcept;
Status unpack_pixel(PixelFormat f, const void* src, Rgba8* out) noexcept;
Status unpack_pixel(PixelFormat f, const void* src, RgbaF* out) noexcept;

// Address of pixel (x, y) of a view; no checks.
inline std::uint8_t* pixel_address(const ColorView& v, std::int32_t x, std::int32_t y) noexcept {
    return v.row(y) + static_cast<std::ptrdiff_t>(x) * bytes_per_pixel(v.format);
}
inline std::uint8_t* pixel_address(const DepthView& v, std::int32_t x, std::int32_t y) noexcept {
    return v.row(y) + static_cast<std::ptrdiff_t>(x) * bytes_per_depth(v.format);
}

// Single-pixel helpers for setup code and tests: each call validates the view (not for inner
// loops). (x, y) outside the view -> index_out_of_range; output null -> null_pointer.
// With Dither::ordered an rgb565 pixel dithers at frame position (origin_x + x, origin_y + y).
Status write_pixel(const ColorView& v, std::int32_t x, std::int32_t y, Rgba8 c,
                   Dither dither = Dither::none) noexcept;
Status write_pixel(const ColorView& v, std::int32_t x, std::int32_t y, RgbaF c) noexcept;
Status read_pixel(const ColorView& v, std::int32_t x, std::int32_t y, Rgba8* out) noexcept;
Status read_pixel(const ColorView& v, std::int32_t x, std::int32_t y, RgbaF* out) noexcept;

// count pixels of row y starting at x, from/to an Rgba8 array. The span must lie inside the
// view (else index_out_of_range, nothing written).
Status write_row(const ColorView& v, std::int32_t x, std::int32_t y, const Rgba8* src,
                 std::int32_t count, Dither dither = Dither::none) noexcept;
Status read_row(const ColorView& v, std::int32_t x, std::int32_t y, Rgba8* dst,
                std::int32_t count) noexcept;

// Fill exactly the view's pixels (never the row padding). Non-finite components ->
// non_finite, nothing written. 8-bit formats clamp to [0, 1]; rgba_f32 stores c unclamped;
// rgb565 is not dithered (a flat colour).
Status clear(const ColorView& v, RgbaF c) noexcept;
Status clear(const ColorView& v, Rgba8 c) noexcept;

// ---- depth -----------------------------------------------------------------------------

// Window z in [0, 1] to stored depth: d16 = round(z * 65535), d32 = round(z * (2^32 - 1)),
// ties toward +inf; z is clamped to [0, 1] and NaN -> 0. d16: the double product of a float
// and a 16-bit integer is exact, so d16 is correctly rounded. d32: the product rounds in
// double (error <= 2^-21), so only a z within 2^-21 of a tie can round the other way.
constexpr std::uint16_t depth_to_d16(float z) noexcept {
    if (!(z > 0.0f)) return 0;
    if (!(z < 1.0f)) return 65535;
    return static_cast<std::uint16_t>(static_cast<std::int32_t>(static_cast<double>(z) * 65535.0 + 0.5));
}
constexpr std::uint32_t depth_to_d32(float z) noexcept {
    if (!(z > 0.0f)) return 0;
    if (!(z < 1.0f)) return 0xFFFFFFFFu;
    return static_cast<std::uint32_t>(
        static_cast<std::uint64_t>(static_cast<double>(z) * 4294967295.0 + 0.5));
}
// Stored depth to window z (nearest float of d / (2^n - 1)).
constexpr float depth_from_d16(std::uint16_t d) noexcept {
    return static_cast<float>(static_cast<double>(d) / 65535.0);
}
constexpr float depth_from_d32(std::uint32_t d) noexcept {
    return static_cast<float>(static_cast<double>(d) / 4294967295.0);
}

// Fill exactly the view's depths with window z. non_finite for NaN/Inf, invalid_value for z
// outside [0, 1]; nothing written then.
Status clear(const DepthView& v, float depth) noexcept;
// Single-depth helpers (validate each call). Same checks as clear().
Status write_depth(const DepthView& v, std::int32_t x, std::int32_t y, float depth) noexcept;
Status read_depth(const DepthView& v, std::int32_t x, std::int32_t y, float* out) noexcept;

}  // namespace pixlit

#endif
