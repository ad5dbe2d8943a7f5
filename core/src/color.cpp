#include "pixlit/core/color.h"

#include <cstring>

namespace pixlit {

namespace {

bool is_finite(float v) noexcept { return v - v == 0.0f; }  // false for NaN and +-Inf

bool known(PixelFormat f) noexcept { return bytes_per_pixel(f) != 0; }

void store_u16(void* dst, std::uint16_t v) noexcept { std::memcpy(dst, &v, sizeof v); }
std::uint16_t load_u16(const void* src) noexcept {
    std::uint16_t v;
    std::memcpy(&v, src, sizeof v);
    return v;
}

// Bytes of one pixel for a known format; the caller checked the format.
void pack_known(PixelFormat f, Rgba8 c, std::uint8_t* dst) noexcept {
    switch (f) {
        case PixelFormat::rgba8888:
            dst[0] = c.r, dst[1] = c.g, dst[2] = c.b, dst[3] = c.a;
            return;
        case PixelFormat::bgra8888:
            dst[0] = c.b, dst[1] = c.g, dst[2] = c.r, dst[3] = c.a;
            return;
        case PixelFormat::rgb565: store_u16(dst, pack_rgb565(c)); return;
        case PixelFormat::l8: dst[0] = luma8(c); return;
        case PixelFormat::rgba_f32: {
            const float v[4] = {unorm8_to_float(c.r), unorm8_to_float(c.g),
                                unorm8_to_float(c.b), unorm8_to_float(c.a)};
            std::memcpy(dst, v, sizeof v);
            return;
        }
    }
}

void pack_known(PixelFormat f, RgbaF c, std::uint8_t* dst) noexcept {
    if (f == PixelFormat::rgba_f32) {
        const float v[4] = {c.r, c.g, c.b, c.a};
        std::memcpy(dst, v, sizeof v);
    } else {
        pack_known(f, to_rgba8(c), dst);
    }
}

Rgba8 unpack_known(PixelFormat f, const std::uint8_t* src) noexcept {
    switch (f) {
        case PixelFormat::rgba8888: return Rgba8{src[0], src[1], src[2], src[3]};
        case PixelFormat::bgra8888: return Rgba8{src[2], src[1], src[0], src[3]};
        case PixelFormat::rgb565: return unpack_rgb565(load_u16(src));
        case PixelFormat::l8: return Rgba8{src[0], src[0], src[0], 255};
        case PixelFormat::rgba_f32: {
            float v[4];
            std::memcpy(v, src, sizeof v);
            return to_rgba8(RgbaF{v[0], v[1], v[2], v[3]});
        }
    }
    return Rgba8{};
}

RgbaF unpack_known_f(PixelFormat f, const std::uint8_t* src) noexcept {
    if (f == PixelFormat::rgba_f32) {
        float v[4];
        std::memcpy(v, src, sizeof v);
        return RgbaF{v[0], v[1], v[2], v[3]};
    }
    return to_rgbaf(unpack_known(f, src));
}

Status check_pixel(const ColorView& v, std::int32_t x, std::int32_t y) noexcept {
    const Status s = validate(v);
    if (s != Status::ok) return s;
    if (x < 0 || y < 0 || x >= v.width || y >= v.height) return Status::index_out_of_range;
    return Status::ok;
}

Status check_span(const ColorView& v, std::int32_t x, std::int32_t y, std::int32_t count,
                  const void* p) noexcept {
    const Status s = validate(v);
    if (s != Status::ok) return s;
    if (p == nullptr) return Status::null_pointer;
    if (count < 0) return Status::invalid_size;
    if (x < 0 || y < 0 || y >= v.height || x > v.width || count > v.width - x)
        return Status::index_out_of_range;
    return Status::ok;
}

// Frame coordinate origin + x reduced mod 4 (all the Bayer matrix uses), computed unsigned
// so that an origin near INT32_MAX cannot overflow.
std::int32_t frame_mod4(std::int32_t origin, std::int32_t x) noexcept {
    return static_cast<std::int32_t>((static_cast<std::uint32_t>(origin) + static_cast<std::uint32_t>(x)) & 3u);
}

Status check_depth(float z) noexcept {
    if (!is_finite(z)) return Status::non_finite;
    if (z < 0.0f || z > 1.0f) return Status::invalid_value;
    return Status::ok;
}

// The bytes of one depth value in format f (4 bytes of room).
void encode_depth(DepthFormat f, float z, std::uint8_t* dst) noexcept {
    switch (f) {
        case DepthFormat::d16: store_u16(dst, depth_to_d16(z)); return;
        case DepthFormat::d32: {
            const std::uint32_t d = depth_to_d32(z);
            std::memcpy(dst, &d, sizeof d);
            return;
        }
        case DepthFormat::f32: std::memcpy(dst, &z, sizeof z); return;
    }
}

// Fill every pixel of v with the bpp bytes at px.
template <class View>
// Writes the first row by doubling (one pixel, then copies of what is already written: about
// log2(width) copies of growing size), then copies it to the other rows; a pattern of one
// repeated byte is a memset per row. A copy of bpp bytes per pixel (a call for a size known
// only at run time) cost 28-64 instructions per pixel; this runs at about memset speed.
// Rows never overlap (validate() checks stride >= width * bpp), so the copies are memcpy.
void fill(const View& v, const std::uint8_t* px, int bpp) noexcept {
    const std::size_t n = static_cast<std::size_t>(bpp);
    const std::size_t row_bytes = static_cast<std::size_t>(v.width) * n;
    bool one_byte = true;
    for (std::size_t i = 1; i < n; ++i) one_byte = one_byte && px[i] == px[0];
    if (one_byte) {
        for (std::int32_t y = 0; y < v.height; ++y) std::memset(v.row(y), px[0], row_bytes);
        return;
    }
    std::uint8_t* first = v.row(0);
    std::memcpy(first, px, n);
    for (std::size_t done = n; done < row_bytes;) {
        const std::size_t c = done < row_bytes - done ? done : row_bytes - done;
        std::memcpy(first + done, first, c);
        done += c;
    }
    for (std::int32_t y = 1; y < v.height; ++y) std::memcpy(v.row(y), first, row_bytes);
}

}  // namespace

Status pack_pixel(PixelFormat f, Rgba8 c, void* dst) noexcept {
    if (!known(f)) return Status::unsupported_format;
    if (dst == nullptr) return Status::null_pointer;
    pack_known(f, c, static_cast<std::uint8_t*>(dst));
    return Status::ok;
}

Status pack_pixel(PixelFormat f, RgbaF c, void* dst) noexcept {
    if (!known(f)) return Status::unsupported_format;
    if (dst == nullptr) return Status::null_pointer;
    pack_known(f, c, static_cast<std::uint8_t*>(dst));
    return Status::ok;
}

Status unpack_pixel(PixelFormat f, const void* src, Rgba8* out) noexcept {
    if (!known(f)) return Status::unsupported_format;
    if (src == nullptr || out == nullptr) return Status::null_pointer;
    *out = unpack_known(f, static_cast<const std::uint8_t*>(src));
    return Status::ok;
}

Status unpack_pixel(PixelFormat f, const void* src, RgbaF* out) noexcept {
    if (!known(f)) return Status::unsupported_format;
    if (src == nullptr || out == nullptr) return Status::null_pointer;
    *out = unpack_known_f(f, static_cast<const std::uint8_t*>(src));
    return Status::ok;
}

Status write_pixel(const ColorView& v, std::int32_t x, std::int32_t y, Rgba8 c,
                   Dither dither) noexcept {
    const Status s = check_pixel(v, x, y);
    if (s != Status::ok) return s;
    std::uint8_t* p = pixel_address(v, x, y);
    if (dither == Dither::ordered && v.format == PixelFormat::rgb565) {
        store_u16(p, pack_rgb565_dither(c, frame_mod4(v.origin_x, x), frame_mod4(v.origin_y, y)));
    } else {
        pack_known(v.format, c, p);
    }
    return Status::ok;
}

Status write_pixel(const ColorView& v, std::int32_t x, std::int32_t y, RgbaF c) noexcept {
    const Status s = check_pixel(v, x, y);
    if (s != Status::ok) return s;
    pack_known(v.format, c, pixel_address(v, x, y));
    return Status::ok;
}

Status read_pixel(const ColorView& v, std::int32_t x, std::int32_t y, Rgba8* out) noexcept {
    const Status s = check_pixel(v, x, y);
    if (s != Status::ok) return s;
    if (out == nullptr) return Status::null_pointer;
    *out = unpack_known(v.format, pixel_address(v, x, y));
    return Status::ok;
}

Status read_pixel(const ColorView& v, std::int32_t x, std::int32_t y, RgbaF* out) noexcept {
    const Status s = check_pixel(v, x, y);
    if (s != Status::ok) return s;
    if (out == nullptr) return Status::null_pointer;
    *out = unpack_known_f(v.format, pixel_address(v, x, y));
    return Status::ok;
}

Status write_row(const ColorView& v, std::int32_t x, std::int32_t y, const Rgba8* src,
                 std::int32_t count, Dither dither) noexcept {
    const Status s = check_span(v, x, y, count, src);
    if (s != Status::ok) return s;
    std::uint8_t* p = pixel_address(v, x, y);
    const std::size_t bpp = static_cast<std::size_t>(bytes_per_pixel(v.format));
    if (dither == Dither::ordered && v.format == PixelFormat::rgb565) {
        const std::int32_t fy = frame_mod4(v.origin_y, y);
        for (std::int32_t i = 0; i < count; ++i, p += bpp)
            store_u16(p, pack_rgb565_dither(src[i], frame_mod4(v.origin_x, x + i), fy));
    } else {
        for (std::int32_t i = 0; i < count; ++i, p += bpp) pack_known(v.format, src[i], p);
    }
    return Status::ok;
}

Status read_row(const ColorView& v, std::int32_t x, std::int32_t y, Rgba8* dst,
                std::int32_t count) noexcept {
    const Status s = check_span(v, x, y, count, dst);
    if (s != Status::ok) return s;
    const std::uint8_t* p = pixel_address(v, x, y);
    const std::size_t bpp = static_cast<std::size_t>(bytes_per_pixel(v.format));
    for (std::int32_t i = 0; i < count; ++i, p += bpp) dst[i] = unpack_known(v.format, p);
    return Status::ok;
}

Status clear(const ColorView& v, RgbaF c) noexcept {
    const Status s = validate(v);
    if (s != Status::ok) return s;
    if (!is_finite(c.r) || !is_finite(c.g) || !is_finite(c.b) || !is_finite(c.a))
        return Status::non_finite;
    std::uint8_t px[16];
    pack_known(v.format, c, px);
    fill(v, px, bytes_per_pixel(v.format));
    return Status::ok;
}

Status clear(const ColorView& v, Rgba8 c) noexcept {
    const Status s = validate(v);
    if (s != Status::ok) return s;
    std::uint8_t px[16];
    pack_known(v.format, c, px);
    fill(v, px, bytes_per_pixel(v.format));
    return Status::ok;
}

Status clear(const DepthView& v, float depth) noexcept {
    Status s = validate(v);
    if (s != Status::ok) return s;
    s = check_depth(depth);
    if (s != Status::ok) return s;
    std::uint8_t px[4];
    encode_depth(v.format, depth, px);
    fill(v, px, bytes_per_depth(v.format));
    return Status::ok;
}

Status write_depth(const DepthView& v, std::int32_t x, std::int32_t y, float depth) noexcept {
    Status s = validate(v);
    if (s != Status::ok) return s;
    if (x < 0 || y < 0 || x >= v.width || y >= v.height) return Status::index_out_of_range;
    s = check_depth(depth);
    if (s != Status::ok) return s;
    encode_depth(v.format, depth, pixel_address(v, x, y));
    return Status::ok;
}

Status read_depth(const DepthView& v, std::int32_t x, std::int32_t y, float* out) noexcept {
    const Status s = validate(v);
    if (s != Status::ok) return s;
    if (x < 0 || y < 0 || x >= v.width || y >= v.height) return Status::index_out_of_range;
    if (out == nullptr) return Status::null_pointer;
    const std::uint8_t* p = pixel_address(v, x, y);
    switch (v.format) {
        case DepthFormat::d16: *out = depth_from_d16(load_u16(p)); break;
        case DepthFormat::d32: {
            std::uint32_t d;
            std::memcpy(&d, p, sizeof d);
            *out = depth_from_d32(d);
            break;
        }
        case DepthFormat::f32: std::memcpy(out, p, sizeof *out); break;
    }
    return Status::ok;
}

}  // namespace pixlit
