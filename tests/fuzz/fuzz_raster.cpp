// Fuzzes Rasterizer::draw (pixlit/raster/raster.h) through the shipped shaders: the bytes
// describe a whole DrawCall (state, positions incl. NaN/Inf/1e30/w <= 0, indices in and out
// of range, varying counts up to and beyond the maximum, strides valid and invalid, colour
// and depth views of every format with padding, odd origins, misalignment, strips). The
// vertex, varying and index arrays are heap blocks of exactly the size the call describes,
// so ASan sees any read past them; colour and depth live in GuardedBuffers. Properties:
//   - no guard byte of the colour or depth buffer changes (nothing written outside a view)
//   - a non-ok status leaves every pixel and depth byte unchanged
//   - inputs this harness classifies as invalid (below) never return ok
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "fuzz_input.h"
#include "guarded_buffer.h"
#include "pixlit/core/view.h"
#include "pixlit/raster/raster.h"
#include "pixlit/raster/shaders.h"

namespace {

using namespace pixlit;
using namespace pixlit::raster;
using pixlit::fuzz::fail;

constexpr std::int32_t kMaxSide = 96;       // colour view at most 96 x 96: a run stays fast
constexpr std::int32_t kMaxVertices = 48;
constexpr std::int32_t kMaxIndices = 96;

// An exactly sized, 16-byte aligned heap block (new[] of the exact byte count).
struct Block {
    std::unique_ptr<std::uint8_t[]> bytes;
    std::size_t size = 0;
    explicit Block(std::size_t n) : bytes(n ? new std::uint8_t[n] : nullptr), size(n) {
        if (n) std::memset(bytes.get(), 0, n);
    }
    void* data() const { return bytes.get(); }
};

std::size_t span(std::int32_t count, std::int32_t stride, std::int32_t last_bytes) {
    if (count <= 0) return 0;
    return static_cast<std::size_t>(count - 1) * static_cast<std::size_t>(stride) +
           static_cast<std::size_t>(last_bytes);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    fuzz::Input in(data, size);
    int expect_fail = 0;   // source line of the rule that makes this call invalid (0: none)

    // ---- colour view ----
    const std::uint8_t cf = in.u8();
    const PixelFormat cformat = static_cast<PixelFormat>(cf % 6u);   // 5 = not a format
    const bool bad_cformat = (cf % 6u) == 5u;
    const std::int32_t bpp = bad_cformat ? 4 : bytes_per_pixel(cformat);
    const std::int32_t cw = in.range(1, kMaxSide), ch = in.range(1, kMaxSide);
    const std::int32_t cpad = in.range(0, 3) * (bad_cformat ? 4 : alignment_of(cformat));
    const std::size_t cmisalign = (in.u8() % 8u == 0) ? 1u : 0u;
    test::GuardedBuffer cbuf(cw, ch, bpp, cw * bpp + cpad, 16, cmisalign);
    ColorView color{cbuf.data(), cw, ch, cbuf.stride_bytes(), cformat, 0, 0};
    color.origin_x = in.range(-40, 200);
    color.origin_y = in.range(-40, 200);
    const std::uint8_t cview_mut = in.u8();
    switch (cview_mut % 16u) {   // declared-invalid views the library can detect
        case 0: color.data = nullptr; break;
        case 1: color.width = in.range(-3, 0); break;
        case 2: color.stride_bytes = color.width * bpp - in.range(1, 8); break;
        case 3: color.origin_x = in.i32(); break;
        default: break;
    }
    if (validate(color) != Status::ok) expect_fail = __LINE__;
    if (cmisalign && !bad_cformat && alignment_of(cformat) > 1 && validate(color) == Status::ok)
        fail("validate(color) accepted a misaligned view");

    // ---- depth view ----
    const std::uint8_t df = in.u8();
    const bool use_depth = (df & 0x80u) == 0;
    const DepthFormat dformat = static_cast<DepthFormat>(df % 4u);
    const bool bad_dformat = (df % 4u) == 3u;
    const std::int32_t dbpp = bad_dformat ? 4 : bytes_per_depth(dformat);
    std::int32_t dw = cw, dh = ch;
    const std::uint8_t dmut = in.u8();
    if (dmut % 8u == 0) dw = in.range(1, kMaxSide);
    if (dmut % 8u == 1) dh = in.range(1, kMaxSide);
    test::GuardedBuffer dbuf(dw, dh, dbpp, dw * dbpp + in.range(0, 2) * dbpp);
    DepthView depth{dbuf.data(), dw, dh, dbuf.stride_bytes(), dformat, color.origin_x,
                    color.origin_y};
    if (dmut % 8u == 2) depth.origin_x += 1;
    if (dmut % 8u == 3) depth.data = static_cast<std::uint8_t*>(depth.data) + 1;   // misaligned
    if (use_depth) {
        if (validate(depth) != Status::ok) expect_fail = __LINE__;
        if (depth.width != color.width || depth.height != color.height ||
            depth.origin_x != color.origin_x || depth.origin_y != color.origin_y)
            expect_fail = __LINE__;
    }

    // ---- state ----
    RasterState st;
    st.viewport.x = in.range(-60, 120);
    st.viewport.y = in.range(-60, 120);
    st.viewport.width = in.range(-2, 200);
    st.viewport.height = in.range(-2, 200);
    if (st.viewport.width <= 0 || st.viewport.height <= 0) expect_fail = __LINE__;
    const std::uint8_t dr = in.u8();
    if (dr & 1u) {
        st.depth_near = in.nasty_float();
        st.depth_far = in.nasty_float();
        if (!(st.depth_near >= 0.0f && st.depth_near <= 1.0f && st.depth_far >= 0.0f &&
              st.depth_far <= 1.0f))
            expect_fail = __LINE__;
    }
    const std::uint8_t sb = in.u8();
    st.cull = static_cast<CullMode>(sb % 4u);          // 3: invalid
    st.front_face = static_cast<FrontFace>((sb >> 2) % 2u);
    st.depth_func = static_cast<DepthFunc>((sb >> 3) % 9u);   // 8: invalid
    st.depth_write = (sb & 0x80u) != 0;
    if (sb % 4u == 3u || (sb >> 3) % 9u == 8u) expect_fail = __LINE__;

    // ---- vertices ----
    VertexInput vin;
    vin.vertex_count = in.range(0, kMaxVertices);
    const std::uint8_t strides = in.u8();
    vin.position_stride_bytes = (strides & 0x80u) ? in.range(-4, 40) : 16 + 4 * (strides % 4u);
    vin.varying_count = (strides & 0x40u) ? in.range(-2, 20) : in.range(0, 8);
    vin.varying_stride_bytes = (strides & 0x20u) ? in.range(-4, 100)
                                                 : 4 * std::max(vin.varying_count, 0) +
                                                       4 * (strides % 2u);
    vin.fixed_count = (strides & 0x10u) ? in.range(-1, 10) : 0;
    vin.fixed_stride_bytes = 4 * std::max(vin.fixed_count, 0) + ((strides & 0x08u) ? 2 : 0);
    if (vin.varying_count < 0 || vin.varying_count > kMaxVaryings || vin.fixed_count < 0 ||
        vin.fixed_count > kMaxFixedVaryings)
        expect_fail = __LINE__;

    const std::int32_t pstride = std::max(vin.position_stride_bytes, 16);
    Block positions(span(vin.vertex_count, pstride, 16));
    for (std::int32_t i = 0; i < vin.vertex_count; ++i) {
        float p[4];
        const std::uint8_t kind = in.u8();
        if (kind % 4u == 0) {
            for (float& c : p) c = in.nasty_float(4.0f);
        } else {   // mostly sane triangles, sometimes behind the eye or huge
            p[3] = (kind % 16u == 1) ? in.nasty_float(2.0f) : 1.0f;
            for (int k = 0; k < 3; ++k) p[k] = in.nasty_float(1.5f) * std::fabs(p[3]);
            if (!std::isfinite(p[0] + p[1] + p[2] + p[3])) p[0] = 0.25f;
        }
        std::memcpy(positions.bytes.get() + static_cast<std::size_t>(i) * static_cast<std::size_t>(pstride), p, 16);
    }
    vin.positions = static_cast<const float*>(positions.data());
    if (in.u8() == 0xFFu) vin.positions = nullptr;

    const std::int32_t vcount = std::max(vin.varying_count, 0);
    const std::int32_t vstride = std::max(vin.varying_stride_bytes, 4 * vcount);
    Block varyings(vcount ? span(vin.vertex_count, vstride, 4 * vcount) : 0);
    if (vcount) {
        for (std::size_t b = 0; b + 4 <= varyings.size; b += 4) {
            const float f = in.nasty_float(2.0f);
            std::memcpy(varyings.bytes.get() + b, &f, 4);
        }
        vin.varyings = static_cast<const float*>(varyings.data());
    }
    const std::int32_t fcount = std::max(vin.fixed_count, 0);
    const std::int32_t fstride = std::max(vin.fixed_stride_bytes, 4 * fcount);
    Block fixeds(fcount ? span(vin.vertex_count, fstride, 4 * fcount) + 4 : 0);
    if (fcount) {
        for (std::size_t b = 0; b + 4 <= fixeds.size; b += 4) {
            const std::int32_t v = in.i32();
            std::memcpy(fixeds.bytes.get() + b, &v, 4);
        }
        vin.fixed_varyings = reinterpret_cast<const std::int32_t*>(fixeds.data());
    }

    // ---- indices ----
    IndexInput ix;
    const std::uint8_t it = in.u8();
    ix.type = static_cast<IndexType>(it % 3u);   // 2: invalid
    ix.count = (it & 0x80u) ? in.range(-3, kMaxIndices) : 3 * in.range(0, kMaxIndices / 3);
    const std::int32_t icount = std::max(ix.count, 0);
    const std::size_t isize = ix.type == IndexType::u16 ? 2u : 4u;
    Block indices(static_cast<std::size_t>(icount) * isize);
    bool any_out_of_range = false;
    for (std::int32_t i = 0; i < icount; ++i) {
        std::uint32_t k = in.u8();
        if (k >= 0xF0u) k = in.u32();
        else if (vin.vertex_count > 0) k %= static_cast<std::uint32_t>(vin.vertex_count);
        if (ix.type == IndexType::u16) {
            const auto k16 = static_cast<std::uint16_t>(k);
            k = k16;
            std::memcpy(indices.bytes.get() + 2u * static_cast<std::size_t>(i), &k16, 2);
        } else {
            std::memcpy(indices.bytes.get() + 4u * static_cast<std::size_t>(i), &k, 4);
        }
        if (k >= static_cast<std::uint32_t>(vin.vertex_count)) any_out_of_range = true;
    }
    ix.indices = indices.data();
    if (ix.count > 0) {
        if (ix.count % 3 != 0 || it % 3u == 2u || any_out_of_range) expect_fail = __LINE__;
        if (vin.positions == nullptr) expect_fail = __LINE__;
        if (vin.position_stride_bytes < 16 || vin.position_stride_bytes % 4 != 0) expect_fail = __LINE__;
    } else if (ix.count < 0) {
        expect_fail = __LINE__;
    }

    DrawCall call;
    call.state = st;
    call.vertices = vin;
    call.indices = ix;
    call.color = color;
    call.depth = use_depth ? &depth : nullptr;

    // ---- arena and the draw ----
    const std::uint8_t ar = in.u8();
    const std::size_t need = Rasterizer::arena_bytes_for(cw, ch, 1 + (ar % 32u), kMaxVaryings,
                                                         kMaxFixedVaryings);
    const std::size_t arena_bytes = (ar & 0x80u) ? need / (1u + (ar % 7u)) : need;
    std::vector<std::uint8_t> arena(arena_bytes + 16);
    Rasterizer r(arena.data(), arena_bytes);

    const std::uint8_t sh = in.u8();
    Status s;
    if (sh & 1u) {
        VaryingColorUniforms u;
        u.first = in.range(-2, 18);
        u.show_depth = (sh & 2u) != 0;
        s = draw_varying_color(r, call, u, Isa::scalar);
        if (s == Status::ok && (sh & 4u) && isa_supported(best_isa()))
            s = draw_varying_color(r, call, u, best_isa());
    } else {
        FlatUniforms u;
        for (float& c : u.rgba) c = in.nasty_float(1.5f);
        s = draw_flat(r, call, u, Isa::scalar);
        if (s == Status::ok && !fuzz::finite4(u.rgba)) fail("draw_flat accepted a non-finite colour");
        if (s == Status::ok && (sh & 4u) && isa_supported(best_isa()))
            s = draw_flat(r, call, u, best_isa());
    }

    if (!cbuf.check_guards().ok()) fail("colour write outside the view", status_name(s));
    if (!dbuf.check_guards().ok()) fail("depth write outside the view", status_name(s));
    if (s != Status::ok) {
        const std::size_t cpix = static_cast<std::size_t>(cw) * static_cast<std::size_t>(ch) *
                                 static_cast<std::size_t>(bpp);
        if (cbuf.count_pixel_bytes_equal(0xCD) != cpix)
            fail("colour written although the draw failed", status_name(s));
        const std::size_t dpix = static_cast<std::size_t>(dw) * static_cast<std::size_t>(dh) *
                                 static_cast<std::size_t>(dbpp);
        if (dbuf.count_pixel_bytes_equal(0xCD) != dpix)
            fail("depth written although the draw failed", status_name(s));
    } else if (expect_fail) {
        char line[32];
        std::snprintf(line, sizeof line, "(fuzz_raster.cpp:%d)", expect_fail);
        fail("draw returned ok for an invalid call", line);
    }
    return 0;
}
