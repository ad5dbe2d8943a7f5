// Cube-map renormalisation in lanes: the lookup that the cube_map and register_combiners
// rungs share. Included by kernel_body.inl inside pp_kernel (V3, I, F, kN and pl are defined
// there). No #include here.
//
// The twin of cube_map.h's select_face + lookup_nearest / lookup_bilinear, lane for lane:
// the same float operations in the same order (no FMA), the same float->int truncations,
// the same integer blend, so the bytes equal the scalar lookup on every ISA
// (perpixel_integer_lanes_test compares them over seeded directions, faces' edges and
// corners). Texels are fetched with gather_u8x4: a 32-bit read of the 3-byte texel starting
// one byte early (so that the last texel of the map never reads past it); the texel at
// offset 0 is read from offset 0 and shifted into place.

// Forced inline where the compiler would call: cube_bytes and the combiner light stage are
// large and called from several places, and as calls their lane arrays go through memory.
#ifndef PIXLIT_PP_HOT
#if defined(__GNUC__)
#define PIXLIT_PP_HOT inline __attribute__((always_inline))
#else
#define PIXLIT_PP_HOT inline
#endif
#endif

// Byte offset of row j of `face` (I32 lanes), n = face size: 3 ((face n + j) n); texel i of
// the row is 3 i further (exact integers: the same offsets as cube_map.h's addressing).
inline I cube_row_offset(I face_n, I j, std::int32_t n) { return simd::mullo(face_n + j, splat_i(3 * n)); }
inline I cube_texel_offset(I face, I i, I j, std::int32_t n) {
    return cube_row_offset(simd::mullo(face, splat_i(n)), j, n) + (i + i + i);
}
// The texel at byte offset `off`, channel c in bits [8 (c + 1), 8 (c + 2)).
inline I cube_texel_word(const std::uint8_t* texels, I off) {
    const simd::M32 z = off == splat_i(0);
    const I w = simd::gather_u8x4(texels, simd::max(off - splat_i(1), splat_i(0)));
    return simd::select(z, simd::sll<8>(w), w);
}
inline I cube_channel(I w, int c) {
    if (c == 0) return simd::srl<8>(w) & splat_i(255);
    if (c == 1) return simd::srl<16>(w) & splat_i(255);
    return simd::srl<24>(w);
}

// The scalar backend (Cortex-M, s390x) looks up lane by lane with branches: the masked lane
// form evaluates all three faces' arithmetic and costs about 2x there. Same face selection,
// addressing and rounding as cube_map.h (a private copy: inline functions must not be shared
// with other ISA TUs); perpixel_integer_lanes_test checks both forms against cube_map.h.
inline void cube_lookup_lane(const pl::KernelUniforms& u, float rx, float ry, float rz,
                             std::int32_t out[3]) {
    const float ax = rx < 0 ? -rx : rx, ay = ry < 0 ? -ry : ry, az = rz < 0 ? -rz : rz;
    std::int32_t face;
    float sc, tc, ma;
    if (ax >= ay && ax >= az) {
        face = rx >= 0 ? 0 : 1;
        sc = rx >= 0 ? -rz : rz;
        tc = -ry;
        ma = ax;
    } else if (ay >= az) {
        face = ry >= 0 ? 2 : 3;
        sc = rx;
        tc = ry >= 0 ? rz : -rz;
        ma = ay;
    } else {
        face = rz >= 0 ? 4 : 5;
        sc = rz >= 0 ? rx : -rx;
        tc = -ry;
        ma = az;
    }
    float s = 0.5f, t = 0.5f;
    if (ma > 0.0f && ma <= 3.4e38f) {
        const float inv = 0.5f / ma;
        s = sc * inv + 0.5f;
        t = tc * inv + 0.5f;
    } else {
        face = 0;
    }
    const std::int32_t n = u.cube_size;
    const float fn = static_cast<float>(n);
    const std::uint8_t* base = u.cube_texels + static_cast<std::size_t>(face) *
                                                   static_cast<std::size_t>(n) *
                                                   static_cast<std::size_t>(n) * 3u;
    const auto at = [&](std::int32_t i, std::int32_t j) {
        return base + (static_cast<std::size_t>(j) * static_cast<std::size_t>(n) +
                       static_cast<std::size_t>(i)) * 3u;
    };
    if (u.cube_filter == pl::cube::Filter::nearest) {
        std::int32_t i = static_cast<std::int32_t>(s * fn), j = static_cast<std::int32_t>(t * fn);
        i = i < 0 ? 0 : (i > n - 1 ? n - 1 : i);
        j = j < 0 ? 0 : (j > n - 1 ? n - 1 : j);
        const std::uint8_t* p = at(i, j);
        for (int c = 0; c < 3; ++c) out[c] = p[c];
        return;
    }
    const std::int32_t uu = static_cast<std::int32_t>(s * fn * 256.0f) - 128;
    const std::int32_t vv = static_cast<std::int32_t>(t * fn * 256.0f) - 128;
    const std::int32_t i0r = uu >> 8, j0r = vv >> 8, wu = uu & 255, wv = vv & 255;
    const auto cl = [n](std::int32_t k) { return k < 0 ? 0 : (k > n - 1 ? n - 1 : k); };
    const std::uint8_t* p00 = at(cl(i0r), cl(j0r));
    const std::uint8_t* p10 = at(cl(i0r + 1), cl(j0r));
    const std::uint8_t* p01 = at(cl(i0r), cl(j0r + 1));
    const std::uint8_t* p11 = at(cl(i0r + 1), cl(j0r + 1));
    const std::int32_t w00 = (256 - wu) * (256 - wv), w10 = wu * (256 - wv);
    const std::int32_t w01 = (256 - wu) * wv, w11 = wu * wv;
    for (int c = 0; c < 3; ++c)
        out[c] = (p00[c] * w00 + p10[c] * w10 + p01[c] * w01 + p11[c] * w11 + 32768) >> 16;
}

// Cube-map renormalisation: bytes per lane (0..255), as I32 lanes.
// cube_bytes_hot is forced inline (the integer rungs' call sites); cube_bytes, the float
// cube_map rung's, is left to the compiler (forced there, the float rung ran about 6% slower).
PIXLIT_PP_HOT void cube_bytes_hot(const pl::KernelUniforms& u, const V3& v, I out[3]) {
    if constexpr (simd::kIsa == ::pixlit::Isa::scalar) {
        alignas(32) float x[kN], y[kN], z[kN];
        alignas(32) std::int32_t b[3][kN];
        simd::store(x, v.x);
        simd::store(y, v.y);
        simd::store(z, v.z);
        for (int i = 0; i < kN; ++i) {
            std::int32_t rgb[3];
            cube_lookup_lane(u, x[i], y[i], z[i], rgb);
            for (int c = 0; c < 3; ++c) b[c][i] = rgb[c];
        }
        for (int c = 0; c < 3; ++c) out[c] = simd::load_i32(b[c]);
        return;
    }
    const F rx = v.x, ry = v.y, rz = v.z;
    const F zero = splat(0.0f);
    // |r| by sign-bit clear: differs from select_face's (r < 0 ? -r : r) only for -0, which
    // compares equal to +0 and is never a valid major axis either way.
    const F ax = simd::abs(rx), ay = simd::abs(ry), az = simd::abs(rz);
    const simd::M32 mx = (ax >= ay) & (ax >= az);
    const simd::M32 my = simd::andnot(mx, ay >= az);
    const simd::M32 px = rx >= zero, py = ry >= zero, pz = rz >= zero;
    I face = simd::select(mx, simd::select(px, splat_i(0), splat_i(1)),
                          simd::select(my, simd::select(py, splat_i(2), splat_i(3)),
                                       simd::select(pz, splat_i(4), splat_i(5))));
    const F sc = simd::select(mx, simd::select(px, -rz, rz), simd::select(my, rx, simd::select(pz, rx, -rx)));
    const F tc = simd::select(my, simd::select(py, rz, -rz), -ry);
    const F ma = simd::select(mx, ax, simd::select(my, ay, az));
    const simd::M32 valid = (ma > zero) & (ma <= splat(3.4e38f));   // zero, NaN, Inf: +X centre
    const F inv = splat(0.5f) / simd::select(valid, ma, splat(1.0f));
    const F s = simd::select(valid, sc * inv + splat(0.5f), splat(0.5f));
    const F t = simd::select(valid, tc * inv + splat(0.5f), splat(0.5f));
    face = simd::select(valid, face, splat_i(0));

    const std::int32_t n = u.cube_size;
    const F fn = simd::to_f32(splat_i(n));
    const I hi = splat_i(n - 1), lo = splat_i(0);
    const auto cl = [&](I k) { return simd::min(simd::max(k, lo), hi); };
    if (u.cube_filter == pl::cube::Filter::nearest) {
        const I i = cl(simd::trunc_i32(s * fn)), j = cl(simd::trunc_i32(t * fn));
        const I w = cube_texel_word(u.cube_texels, cube_texel_offset(face, i, j, n));
        for (int c = 0; c < 3; ++c) out[c] = cube_channel(w, c);
        return;
    }
    // 8 fraction bits; s in [0, 1] so uu in [-128, 256 n - 128] (cube_map.h lookup_bilinear).
    const F k256 = splat(256.0f);
    const I uu = simd::trunc_i32(s * fn * k256) - splat_i(128);
    const I vv = simd::trunc_i32(t * fn * k256) - splat_i(128);
    const I i0r = simd::sra<8>(uu), j0r = simd::sra<8>(vv);
    const I wu = uu & splat_i(255), wv = vv & splat_i(255);
    const I i0 = cl(i0r), i1 = cl(i0r + splat_i(1)), j0 = cl(j0r), j1 = cl(j0r + splat_i(1));
    const I face_n = simd::mullo(face, splat_i(n));
    const I r0 = cube_row_offset(face_n, j0, n), r1 = cube_row_offset(face_n, j1, n);
    const I c0 = i0 + i0 + i0, c1 = i1 + i1 + i1;
    const I t00 = cube_texel_word(u.cube_texels, r0 + c0);
    const I t10 = cube_texel_word(u.cube_texels, r0 + c1);
    const I t01 = cube_texel_word(u.cube_texels, r1 + c0);
    const I t11 = cube_texel_word(u.cube_texels, r1 + c1);
    const I iwu = splat_i(256) - wu, iwv = splat_i(256) - wv;
    // cube_map.h's four-tap sum p00 (256-wu)(256-wv) + p10 wu (256-wv) + p01 (256-wu) wv +
    // p11 wu wv, regrouped exactly as top (256 - wv) + bot wv with top, bot the horizontal
    // blends. Those are <= 255 * 256 = 65280 < 2^16, so they are formed two channels per I32
    // lane in its 16-bit halves by I16 mullo (exact: the products are below 2^16; the weight
    // sits in both halves, so the halves' memory order does not matter): (R | B) of a row, and
    // (G of row 0 | G of row 1). The vertical step is in I32: sum <= 255 * 65536.
    const I m_rb = splat_i(0x00FF00FF), lo16 = splat_i(0xFFFF);
    const auto rb = [&](I w) { return simd::srl<8>(w) & m_rb; };
    const auto g = [&](I w) { return simd::srl<16>(w) & splat_i(255); };
    const simd::I16 wu2 = simd::as_i16(wu | simd::sll<16>(wu)), iwu2 = simd::as_i16(iwu | simd::sll<16>(iwu));
    const auto hblend = [&](I a, I b) {
        return simd::as_i32(simd::mullo(simd::as_i16(a), iwu2) + simd::mullo(simd::as_i16(b), wu2));
    };
    const I rb_top = hblend(rb(t00), rb(t10)), rb_bot = hblend(rb(t01), rb(t11));
    const I g_tb = hblend(g(t00) | simd::sll<16>(g(t01)), g(t10) | simd::sll<16>(g(t11)));
    const auto vblend = [&](I top, I bot) {
        return simd::sra<16>(simd::mullo(top, iwv) + simd::mullo(bot, wv) + splat_i(32768));
    };
    out[0] = vblend(rb_top & lo16, rb_bot & lo16);
    out[1] = vblend(g_tb & lo16, simd::srl<16>(g_tb));
    out[2] = vblend(simd::srl<16>(rb_top), simd::srl<16>(rb_bot));
}

inline void cube_bytes(const pl::KernelUniforms& u, const V3& v, I out[3]) { cube_bytes_hot(u, v, out); }

inline V3 normalize_cube(const pl::KernelUniforms& u, const V3& v) {
    I b[3];
    cube_bytes(u, v, b);
    const F k = splat(1.0f / 255.0f);
    const auto dec = [&](I x) { return simd::to_f32(x + x - splat_i(255)) * k; };
    return {dec(b[0]), dec(b[1]), dec(b[2])};
}
