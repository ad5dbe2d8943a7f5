// Cube-map renormalisation in lanes: the per-lane lookup that the cube_map and
// register_combiners rungs share. Included by kernel_body.inl inside pp_kernel (V3, I, F,
// kN and pl are defined there). No #include here.

// Cube-map lookup per lane: the same face selection, addressing and rounding as
// cube_map.h (a private copy: inline functions must not be shared with other ISA TUs).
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
inline void cube_bytes(const pl::KernelUniforms& u, const V3& v, I out[3]) {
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
}

inline V3 normalize_cube(const pl::KernelUniforms& u, const V3& v) {
    I b[3];
    cube_bytes(u, v, b);
    const F k = splat(1.0f / 255.0f);
    const auto dec = [&](I x) { return simd::to_f32(x + x - splat_i(255)) * k; };
    return {dec(b[0]), dec(b[1]), dec(b[2])};
}
