// The register-combiner rungs in lanes: the twin of combiners.h's arithmetic and the
// GeForce2 combiner program. Included by kernel_body.inl inside pp_kernel, after the
// texture fetches and kernel_cube.inl. No #include here.
//
// 16-bit lanes. Every combiner value is Rc9 (combiners.h: -255..255, 1.0 = 255), so the
// program runs in I16 lanes, and each I16 vector carries TWO groups of kN pixel values: the
// "pair" layout of pack_i16(lo, hi), lanes [0, kN) = quantity A of the block's pixels and
// [kN, 2 kN) = quantity B. The program pairs quantities that go through the same operations:
// (L | V) through the Newton step, (L | H) through dot3 with N, (N.L | N.H) through the
// clamps, (diffuse | specular) through the colour products, (primary | secondary) through the
// accumulation. So one 16-bit op does the work of two 32-bit ops on 2 kN values, and no
// 32-bit multiply is left. The operations are the exact integer functions of combiners.h
// (same rounding, same saturation, same order), so the bytes are those of the I32 program
// and of the scalar model (perpixel_integer_lanes_test checks both on every ISA).

// ---- register-combiner arithmetic in 32-bit lanes (alpha, and the test hook's reference) --

inline I rc_clamp_s(I v) { return simd::min(simd::max(v, splat_i(-255)), splat_i(255)); }
inline I rc_clamp_u(I v) { return simd::min(simd::max(v, splat_i(0)), splat_i(255)); }
inline I rc_div255(I p) {
    const I t = p + splat_i(128);
    return simd::sra<8>(t + simd::sra<8>(t));
}
inline I rc_mul_u(I a, I b) { return rc_div255(simd::mullo(a, b)); }   // both >= 0
inline I to_rc(F x) { return simd::round_i32(x * splat(255.0f)); }   // saturated by pack_i16 + clamp
inline I to_rc_u(F x) { return rc_clamp_u(simd::round_i32(x * splat(255.0f))); }

// ---- Rc9 pairs in 16-bit lanes ---------------------------------------------------------

using P = simd::I16;
// Limits of the 16-bit program, derived from the format (combiners.h has the product bound):
// - a product of two Rc9 magnitudes is <= 65025, held as the unsigned bits of an I16 lane;
//   its /255 rounding (t = p + 128, t + (t >> 8)) stays <= 65407 < 2^16, with logical shifts;
// - a dot3 sum is <= 3 * 255, a Newton or H sum <= 2 * 255, self-shadow x8 <= 8 * 255: all
//   inside a signed 16-bit lane before their clamp.
static_assert(pl::rc::kOne * pl::rc::kOne + 128 + ((pl::rc::kOne * pl::rc::kOne + 128) >> 8) <= 65535,
              "the rounded Rc9 product fits an unsigned 16-bit lane");
static_assert(8 * pl::rc::kOne <= 32767 && 3 * pl::rc::kOne <= 32767, "sums fit a signed 16-bit lane");

inline P ps(std::int32_t v) { return simd::set1_i16(static_cast<std::int16_t>(v)); }
inline P pair(I lo, I hi) { return simd::pack_i16(lo, hi); }
inline P pair(std::int32_t lo, std::int32_t hi) { return simd::pack_i16(splat_i(lo), splat_i(hi)); }
inline P lo_mask() { return simd::pack_i16(splat_i(-1), splat_i(0)); }
// Lanes [0, kN) from `lo_from`, [kN, 2 kN) from `hi_from`.
inline P blend_lo(P lo_from, P hi_from) {
    const P m = lo_mask();
    return (lo_from & m) | simd::andnot(m, hi_from);
}
inline P dup_lo(P x) { return blend_lo(x, simd::swap_halves(x)); }
inline P p_clamp_s(P v) { return simd::min(simd::max(v, ps(-255)), ps(255)); }
inline P p_clamp_u(P v) { return simd::min(simd::max(v, ps(0)), ps(255)); }
// (m ^ s) - s with s = 0 or -1: m or -m.
inline P p_apply_sign(P m, P s) { return (m ^ s) - s; }

// The products below are the integer functions of combiners.h, written with fewer lane
// operations where an ISA has the instruction; every form gives the same bits (the proofs
// are beside each, and perpixel_integer_lanes_test compares every product, Newton step and
// half of the Rc9 domain with combiners.h on every compiled ISA: rc_ops_hook).
//
// div255_round(p) = (t + (t >> 8)) >> 8 with t = p + 128 <= 65153 equals (257 t) >> 16: for an
// integer t, floor((t + floor(t / 256)) / 256) = floor((t + t / 256) / 256) (the numerator
// t + floor(t / 256) is an integer, and adding the dropped fraction < 1 cannot reach the next
// multiple of 256), and (t + t / 256) / 256 = 257 t / 65536. x86 has that as one unsigned
// multiply-high (pmulhuw, SSE2); NEON folds t + (t >> 8) into one shift-and-accumulate.
// psignw (AVX2, SSSE3) negates m where s < 0 and zeroes it where s == 0: sign(sign(m, a), b)
// is m signed by a b, and is 0 (= m) when a or b is 0.
// The intrinsics take one block of the ISA (simd1, kernel_body.inl); per_block runs them on
// each half of paired lanes.
#if defined(PIXLIT_PLATFORM_SIMD_AVX2_H) || defined(PIXLIT_PLATFORM_SIMD_SSE2_H) || defined(PIXLIT_PLATFORM_SIMD_AVX512_H)
inline P p_mulhi_u16(P a, P b) {   // high 16 bits of the unsigned 32-bit product
    return per_block(a, b, [](simd1::I16 x, simd1::I16 y) {
#if defined(PIXLIT_PLATFORM_SIMD_AVX2_H)
        return simd1::I16{_mm256_mulhi_epu16(x.v, y.v)};
#elif defined(PIXLIT_PLATFORM_SIMD_AVX512_H)
        return simd1::I16{_mm512_mulhi_epu16(x.v, y.v)};
#else
        return simd1::I16{_mm_mulhi_epu16(x.v, y.v)};
#endif
    });
}
inline P p_div255(P p) { return p_mulhi_u16(p + ps(128), ps(257)); }
#elif defined(PIXLIT_PLATFORM_SIMD_NEON_H)
inline P p_div255(P p) {
    return per_block(p + ps(128), [](simd1::I16 x) {
        const uint16x8_t t = vreinterpretq_u16_s16(x.v);
        return simd1::I16{vreinterpretq_s16_u16(vshrq_n_u16(vsraq_n_u16(t, t, 8), 8))};
    });
}
#else
inline P p_div255(P p) {   // combiners.h div255_round on the unsigned bits of p (<= 65025)
    const P t = p + ps(128);
    return simd::srl<8>(t + simd::srl<8>(t));
}
#endif
#if defined(PIXLIT_PLATFORM_SIMD_AVX2_H)
inline P p_sign(P m, P s) {
    return per_block(m, s, [](simd1::I16 x, simd1::I16 y) { return simd1::I16{_mm256_sign_epi16(x.v, y.v)}; });
}
#endif
// m (>= 0) with the sign of a b (m is 0 where a or b is), and with the sign of v.
#if defined(PIXLIT_PLATFORM_SIMD_AVX2_H)
inline P p_sign2(P m, P a, P b) { return p_sign(p_sign(m, a), b); }
inline P p_sign1(P m, P v) { return p_sign(m, v); }
#else
inline P p_sign2(P m, P a, P b) { return p_apply_sign(m, simd::sra<15>(a ^ b)); }
inline P p_sign1(P m, P v) { return p_apply_sign(m, simd::sra<15>(v)); }
#endif
inline P p_mul_u(P a, P b) { return p_div255(simd::mullo(a, b)); }   // both in [0, 255]
// output(div255_round(p), half) = (div255_round(p) + 1) >> 1 for p in [0, 65025]. x86:
// (mulhu(p + 383, 257)) >> 1, one add fewer: (floor(257 (p + 128) / 65536) + 1) >> 1 =
// floor((257 (p + 383) + 1) / 131072), which equals floor(257 (p + 383) / 131072) unless
// 257 (p + 383) = -1 mod 131072; no p in [0, 65025] is (checked exhaustively).
#if defined(PIXLIT_PLATFORM_SIMD_AVX2_H) || defined(PIXLIT_PLATFORM_SIMD_SSE2_H) || defined(PIXLIT_PLATFORM_SIMD_AVX512_H)
inline P p_half_div255(P p) { return simd::srl<1>(p_mulhi_u16(p + ps(383), ps(257))); }
#else
inline P p_half_div255(P p) { return simd::srl<1>(p_div255(p) + ps(1)); }
#endif
// combiners.h mul: magnitudes rounded, sign applied after; aa = |a|, ab = |b| (the callers
// share them between products).
inline P p_mul_abs(P a, P b, P aa, P ab) { return p_sign2(p_div255(simd::mullo(aa, ab)), a, b); }
inline P p_mul(P a, P b) { return p_mul_abs(a, b, simd::abs(a), simd::abs(b)); }
inline P p_dot3(const P a[3], const P b[3]) {
    return p_clamp_s((p_mul(a[0], b[0]) + p_mul(a[1], b[1])) + p_mul(a[2], b[2]));
}
inline P p_half(P v) {   // OutScale::half: round half away from zero (|v| <= 32767)
    return p_sign1(simd::srl<1>(simd::abs(v) + ps(1)), v);
}
// combiners.h newton_step for |v| <= 255 (every caller clamps v to Rc9 first), in fewer
// operations with the same bits: dot3(v, v) is a sum of three non-negative products, so its
// signed and unsigned clamps are one min with 255; one_minus_d = 255 - d >= 0, so
// mul(v, one_minus_d) = sign(v) div255(|v| one_minus_d), and output(., half) of it is
// sign(v) m with m = (div255(|v| one_minus_d) + 1) >> 1 (0 where v is 0), <= 128: its clamp
// is the identity. v + sign(v) m has v's sign, so its clamp to [-255, 255] is
// sign(v) min(|v| + m, 255).
inline void p_newton(const P v[3], P out[3]) {
    P av[3];
    for (int c = 0; c < 3; ++c) av[c] = simd::abs(v[c]);
    const P d = simd::min((p_mul_u(av[0], av[0]) + p_mul_u(av[1], av[1])) + p_mul_u(av[2], av[2]), ps(255));
    const P one_minus_d = ps(255) - d;
    for (int c = 0; c < 3; ++c) {
        const P m = p_half_div255(simd::mullo(av[c], one_minus_d));
        out[c] = p_sign1(simd::min(av[c] + m, ps(255)), v[c]);
    }
}
inline P p_pow(P x, std::int32_t e) {   // e: reachable exponent, uniform; spec_pow's twin
    P result = ps(255), base = x;
    bool have = false;
    while (e > 0) {
        if (e & 1) {
            result = have ? p_mul_u(result, base) : base;
            have = true;
        }
        e >>= 1;
        if (e > 0) base = p_mul_u(base, base);
    }
    return result;
}

// ---- the combiner program on Rc9 inputs (shared by the paths and by the test hook) ------

// The uniforms of one light as the program reads them, pre-paired once per block.
struct RcLightConst {
    P amb_zero[3];    // (ambient_c | 0)
    P dif_spec[3];    // (diffuse_c | specular_c)
};
inline RcLightConst rc_light_const(const std::int32_t amb[3], const std::int32_t dif[3], const std::int32_t spc[3]) {
    RcLightConst k;
    for (int c = 0; c < 3; ++c) {
        k.amb_zero[c] = pair(amb[c], 0);
        k.dif_spec[c] = pair(dif[c], spc[c]);
    }
    return k;
}

// One light into (primary | secondary) `acc`: lh = (L | H) renormalised, n = (N | N),
// ss = self-shadow factor (both halves), att = attenuation (I32 lanes, 0..255) or null.
template <bool kSpecular, bool kSelfShadow>
PIXLIT_PP_HOT void rc_light(const P n[3], const P lh[3], P ss, const I* att, const RcLightConst& k,
                     std::int32_t exponent, P acc[3]) {
    const P d = p_dot3(n, lh);   // (N.L | N.H), in [-255, 255]
    const P du = simd::max(d, ps(0));
    P x;                         // (diffuse | specular), both unsigned
    if constexpr (kSpecular) {
        x = blend_lo(du, p_pow(du, exponent));
        if constexpr (kSelfShadow) x = p_mul_u(x, ss);
        if (att) x = p_mul_u(x, pair(splat_i(255), *att));   // x 255 is exact: spec * att only
        // Specular only where N.L > 0 (the diffuse half is 0 there already).
        const P ndl_pos = simd::sra<15>(ps(0) - d);
        x = x & (lo_mask() | simd::swap_halves(ndl_pos));
    } else {
        x = du;
        if constexpr (kSelfShadow) x = p_mul_u(x, ss);
        x = x & lo_mask();
    }
    for (int c = 0; c < 3; ++c) {
        // (lit_c | spec * s_c): lit = clamp(a + diff * d); the specular half needs no clamp.
        // The constants and acc are unsigned Rc9 (to_rc_u, rc_base), the products >= 0: the
        // sums are >= 0 and their clamps to [0, 255] are one min.
        const P y = simd::min(k.amb_zero[c] + p_mul_u(x, k.dif_spec[c]), ps(255));
        acc[c] = simd::min(acc[c] + (att ? p_mul_u(pair(*att, splat_i(255)), y) : y), ps(255));
    }
}

// Final combiner and the RGBA8 store: A*B + (1-A)*C + D with A = colour, B = texel, C = 0,
// D = specular (separate specular) or the clamped sum times the texel.
template <bool kBaseTexture, bool kSeparateSpecular>
inline I rc_finish(const P acc[3], I alpha, const I tex[4]) {
    I rgb[3];
    for (int c = 0; c < 3; ++c) {
        P v;
        if constexpr (kBaseTexture && kSeparateSpecular) {
            const P m = p_mul_u(acc[c], pair(tex[c], splat_i(255)));
            v = simd::min(m + simd::swap_halves(m), ps(255));
        } else {
            v = simd::min(acc[c] + simd::swap_halves(acc[c]), ps(255));   // acc >= 0 (rc_light)
            if constexpr (kBaseTexture) v = p_mul_u(v, pair(tex[c], tex[c]));
        }
        rgb[c] = simd::widen_lo(v);
    }
    if constexpr (kBaseTexture) alpha = rc_mul_u(alpha, tex[3]);
    return rgb[0] | simd::sll<8>(rgb[1]) | simd::sll<16>(rgb[2]) | simd::sll<24>(alpha);
}

// (L | V) from the interpolated vectors (Rc9 after conversion) -> Newton -> (L | H).
// Forced inline (paired lanes: GCC called it out of line, as it never did at 8 lanes).
PIXLIT_SIMD_INLINE void rc_newton_lh(const I l0[3], const I v0[3], P lh[3]) {
    P lv0[3], lv[3], h0[3], h1[3], h[3];
    for (int c = 0; c < 3; ++c) lv0[c] = p_clamp_s(pair(l0[c], v0[c]));
    p_newton(lv0, lv);
    // (L + V) / 2 is cos(angle / 2) long: two Newton steps bring it back.
    for (int c = 0; c < 3; ++c) h0[c] = p_clamp_s(p_half(lv[c] + simd::swap_halves(lv[c])));
    p_newton(h0, h1);
    p_newton(h1, h);
    for (int c = 0; c < 3; ++c) lh[c] = blend_lo(lv[c], h[c]);
}

// ---- per-draw constants ------------------------------------------------------------------

// What the program computes identically for every pixel of a draw, computed once per draw
// (CombinerShader, from draw_variant) by the same lane functions on splat inputs, so the
// bits are those of the per-pixel evaluation: the reachable exponent, the paired base colour
// (the accumulator's start) and the alpha, each light's paired colours, and on the
// texel-matrix path (L | H) of a directional light with an infinite viewer (L and V are
// uniforms there; the renormalisation of L, V and (L + V) / 2 by cube lookups or Newton steps
// is the same for every pixel).
struct RcDraw {
    std::int32_t exponent = 1;
    // As vectors: built per block from the scalars, each was a broadcast and a pack (GCC keeps
    // no uniform in a register across blocks: the colour stores may alias them).
    P base[3];   // (rc_base_c | 0)
    I alpha;     // rc_alpha
    bool constant_lh[pl::kMaxPerPixelLights] = {false, false, false};
    RcLightConst k[pl::kMaxPerPixelLights];
    P lh[pl::kMaxPerPixelLights][3];
};

template <pl::VariantCode Code>
inline RcDraw rc_prepare(const pl::KernelUniforms& uu) {
    constexpr pl::VariantKey K = pl::decode(Code);
    constexpr bool kTm = K.path == pl::Path::texel_matrix;
    constexpr bool kLocalViewer = (K.features & pl::kFeatLocalViewer) != 0;
    RcDraw d;
    d.exponent = pl::rc::reachable_exponent(uu.rc_exponent, uu.budget);
    for (int c = 0; c < 3; ++c) d.base[c] = pair(uu.rc_base[c], 0);
    d.alpha = splat_i(uu.rc_alpha);
    for (int i = 0; i < K.light_count; ++i) {
        const pl::KernelLight& lt = uu.light[i];
        d.k[i] = rc_light_const(lt.rc_ambient, lt.rc_diffuse, lt.rc_specular);
        for (int c = 0; c < 3; ++c) d.lh[i][c] = ps(0);
        const bool positional = ((K.positional_mask >> i) & 1) != 0;
        if (!kTm || positional || kLocalViewer) continue;
        d.constant_lh[i] = true;
        const V3 l{splat(lt.position_eye[0]), splat(lt.position_eye[1]), splat(lt.position_eye[2])};
        const V3 view{splat(0.0f), splat(0.0f), splat(1.0f)};
        if constexpr (K.rung == pl::Rung::register_combiners) {
            I lb[3], hb[3];
            cube_bytes_hot(uu, l, lb);
            cube_bytes_hot(uu, add(l, view), hb);
            for (int c = 0; c < 3; ++c) d.lh[i][c] = pair(lb[c] + lb[c] - splat_i(255), hb[c] + hb[c] - splat_i(255));
        } else {
            const I l0[3] = {to_rc(l.x), to_rc(l.y), to_rc(l.z)};
            const I v0[3] = {to_rc(view.x), to_rc(view.y), to_rc(view.z)};
            rc_newton_lh(l0, v0, d.lh[i]);
        }
    }
    return d;
}

// ---- trilinear bytes --------------------------------------------------------------------

// Trilinear in bytes: the two levels fetch_float_mip selects (same lod, same level choice,
// lanes independent of their neighbours), each by fetch_bytes' bilinear (8-bit weights, one
// rounding), blended by an 8-bit weight w = trunc(256 frac) with one rounding:
// (lo (256 - w) + hi w + 128) >> 8 (<= 65280 + 128: the sum fits an I32 lane, and would fit
// an unsigned 16-bit one).
// Error bound against fetch_float_mip (float bilinear per level, float blend): a level's
// byte bilinear is within 255/256 per truncated weight (two) + 0.5 rounding < 2.5 of the
// float bilinear; the blend is convex (keeps that), its weight truncation adds < 255/256 and
// its rounding 0.5: < 4 per channel (integer_rungs.h kTrilinearBytesMaxError;
// perpixel_integer_lanes_test measures it on seeded uv and derivatives on every ISA). Valid
// for every lod: where lod <= 0 or there is one level it is fetch_bytes' bilinear on level 0
// (the same bytes).

template <class B>
inline void fetch_bytes_mip(const pl::KernelMips& m, const B& in, std::int32_t uv_slot, F u, F v, I rgba[4]) {
    const F rho2 = mip_rho2(m.level[0], in, uv_slot);
    const M minify = (rho2 > splat(1.0f)) & (rho2 <= splat(3.40282347e38f));
    const std::uint32_t live = simd::movemask(minify) & in.mask;
    if (live == 0 || m.count <= 1) {
        fetch_bytes(m.level[0], pl::TexFilter::bilinear, u, v, rgba);
        return;
    }
    const std::int32_t top = m.count - 1;
    F lod = splat(0.5f) * log2_lanes(simd::select(minify, rho2, splat(1.0f)));
    lod = simd::min(lod, splat(static_cast<float>(top)));
    const F fl = simd::floor(lod);
    const I w = simd::trunc_i32((lod - fl) * splat(256.0f));   // 0..255; 0 on the last level
    const I d = simd::trunc_i32(fl);
    alignas(32) std::int32_t dl[kN];
    simd::store(dl, d);
    std::int32_t dmin = top, dmax = 0;
    for (std::size_t i = 0; i < static_cast<std::size_t>(kN); ++i) {
        if (((in.mask >> i) & 1u) == 0) continue;
        dmin = dl[i] < dmin ? dl[i] : dmin;
        dmax = dl[i] > dmax ? dl[i] : dmax;
    }
    if (dmin > dmax) dmin = dmax;
    const std::int32_t last = dmax + 1 < top ? dmax + 1 : top;
    I lo[4], hi[4];
    for (int c = 0; c < 4; ++c) lo[c] = hi[c] = splat_i(0);
    for (std::int32_t level = dmin; level <= last; ++level) {
        I smp[4];
        fetch_bytes<false>(m.level[static_cast<std::size_t>(level)], pl::TexFilter::bilinear, u, v, smp);
        const M is_lo = d == splat_i(level), is_hi = (d + splat_i(1)) == splat_i(level);
        for (int c = 0; c < 4; ++c) {
            lo[c] = simd::select(is_lo, smp[c], lo[c]);
            hi[c] = simd::select(is_hi, smp[c], hi[c]);
        }
    }
    const I iw = splat_i(256) - w;
    for (int c = 0; c < 4; ++c)
        rgba[c] = simd::srl<8>(simd::mullo(lo[c], iw) + simd::mullo(hi[c], w) + splat_i(128));
}

// The filtered texture for the program: trilinear only in the derivative kernel (Deriv),
// otherwise fetch_bytes (trilinear without derivatives reads bilinearly). uv: the variant's
// uv slot (a compile-time constant at the call sites).
template <bool Deriv, class B>
PIXLIT_PP_HOT void rc_fetch(const pl::KernelUniforms& uu, const pl::KernelTexture& t, const pl::KernelMips& m,
                     const B& in, std::int32_t uv, I rgba[4]) {
    const F tu = load_v(in, uv), tv = load_v(in, uv + 1);
    if constexpr (Deriv) {
        if (uu.filter == pl::TexFilter::trilinear) {
            fetch_bytes_mip(m, in, uv, tu, tv, rgba);
            return;
        }
    }
    fetch_bytes(t, uu.filter, tu, tv, rgba);
}

// ---- texel-matrix path at the integer rungs (GeForce3 style) ------------------------------

// RowRc9: the interpolated eye-space rows T, B, N (float varyings) in Rc9 units after division
// by a per-pixel common factor q = max(1, largest |component| of the nine), rounded:
// row_rc = round(row * 255 / q). q is exactly 1 for any frame whose components lie in [-1, 1]
// (every unit frame; render.cpp scales the frame so that N is unit), so then the rows are
// correctly rounded Rc9 (error <= 0.5 LSB per component). Under non-uniform scale T and B may
// be longer than 1: q keeps every component inside Rc9 and scales n_eye as a whole, so its
// direction is kept and only its length (restored below) changes.
inline constexpr float kRowRc9One = static_cast<float>(pl::rc::kOne);
static_assert(3 * pl::rc::kOne <= 32767, "a texel-matrix row sum (three Rc9 products) fits a signed 16-bit lane");

inline void to_row_rc9(const V3& r, F k, I out[3]) {
    out[0] = simd::round_i32(r.x * k);
    out[1] = simd::round_i32(r.y * k);
    out[2] = simd::round_i32(r.z * k);
}

// n_eye = T m.x + B m.y + N m.z by the combiner's dot3 per output component (each product
// correctly rounded, the sum clamped to [-1, 1]: <= 1.5 LSB per component), then renormalised:
// - combiner_newton: two Newton steps (combiners.h newton_step); valid for |n_eye| in
//   [0.7, 1.2] (one step needs [0.8, 1]): a unit frame gives |n_eye| within 1.5% of the
//   fetched normal's length, so the bound is that of the surface-local Newton rung; a frame
//   with q > 1.3 (rows longer than 1.3 under strong non-uniform scale) leaves n short;
// - register_combiners: the normalization cube map looked up with n_eye (exact int -> float),
//   whose length does not matter (cube_map.h states the angular error per face size).
// The geometric normal (self-shadowing) goes through the same steps in the other half.
template <pl::VariantCode Code, bool Deriv, class B>
PIXLIT_PP_SHADE_INLINE inline void shade_combiners_tm(const pl::KernelUniforms& uu, const RcDraw& dc, const B& in, Out& out) {
constexpr pl::VariantKey K = pl::decode(Code);
constexpr pl::VaryingLayout kLay = pl::detail::layout_for(K);
constexpr auto has = [](std::uint16_t f) { return (K.features & f) != 0; };
constexpr auto positional = [](int i) { return ((K.positional_mask >> i) & 1) != 0; };
constexpr bool kCube = K.rung == pl::Rung::register_combiners;
    const V3 t_row = load_v3(in, kLay.frame);
    const V3 b_row = load_v3(in, kLay.frame + 3);
    const V3 n_row = load_v3(in, kLay.frame + 6);
    constexpr bool kNeedsPosition = K.positional_mask != 0 || has(pl::kFeatLocalViewer);
    V3 p_eye{splat(0.0f), splat(0.0f), splat(0.0f)};
    if constexpr (kNeedsPosition) p_eye = load_v3(in, kLay.position);
    I nr[3];
    P ng[3];   // (n_eye | n_geometric)
    if constexpr (has(pl::kFeatNormalMap)) {
        F q = splat(1.0f);
        const V3* const rows[3] = {&t_row, &b_row, &n_row};
        for (const V3* r : rows)
            q = simd::max(q, simd::max(simd::max(simd::abs(r->x), simd::abs(r->y)), simd::abs(r->z)));
        const F k = splat(kRowRc9One) / q;
        I tr[3], br[3];
        to_row_rc9(t_row, k, tr);
        to_row_rc9(b_row, k, br);
        to_row_rc9(n_row, k, nr);
        I m[4];
        rc_fetch<Deriv>(uu, uu.normal_map, uu.normal_map_mips, in, kLay.uv, m);
        P mm[3];
        for (int c = 0; c < 3; ++c) {
            const I e = m[c] + m[c] - splat_i(255);
            mm[c] = pair(e, e);
        }
        const P rows_xy[3] = {p_clamp_s(pair(tr[0], tr[1])), p_clamp_s(pair(br[0], br[1])), p_clamp_s(pair(nr[0], nr[1]))};
        const P rows_z[3] = {p_clamp_s(pair(tr[2], tr[2])), p_clamp_s(pair(br[2], br[2])), p_clamp_s(pair(nr[2], nr[2]))};
        const P nxy = p_dot3(rows_xy, mm), nz = p_dot3(rows_z, mm);   // (n.x | n.y), (n.z | n.z)
        ng[0] = blend_lo(nxy, p_clamp_s(pair(nr[0], nr[0])));
        ng[1] = blend_lo(simd::swap_halves(nxy), p_clamp_s(pair(nr[1], nr[1])));
        ng[2] = blend_lo(nz, p_clamp_s(pair(nr[2], nr[2])));
    } else {
        to_row_rc9(n_row, splat(kRowRc9One), nr);
        for (int c = 0; c < 3; ++c) ng[c] = p_clamp_s(pair(nr[c], nr[c]));
    }
    P nh[3];   // renormalised (n_eye | n_geometric)
    if constexpr (kCube) {
        I b[3];
        cube_bytes_hot(uu, V3{simd::to_f32(simd::widen_lo(ng[0])), simd::to_f32(simd::widen_lo(ng[1])),
                          simd::to_f32(simd::widen_lo(ng[2]))}, b);
        for (int c = 0; c < 3; ++c) nh[c] = blend_lo(pair(b[c] + b[c] - splat_i(255), splat_i(0)), ng[c]);
    } else {
        P a[3];
        p_newton(ng, a);
        p_newton(a, nh);
    }
    P n[3];
    for (int c = 0; c < 3; ++c) n[c] = dup_lo(nh[c]);

    V3 view{splat(0.0f), splat(0.0f), splat(1.0f)};
    if constexpr (has(pl::kFeatLocalViewer))
        view = normalize_float<pl::Rung::float_exact>({-p_eye.x, -p_eye.y, -p_eye.z});
    [[maybe_unused]] const I v0[3] = {to_rc(view.x), to_rc(view.y), to_rc(view.z)};

    P acc[3] = {dc.base[0], dc.base[1], dc.base[2]};
    for (int i = 0; i < K.light_count; ++i) {
        const pl::KernelLight& lt = uu.light[i];
        // L per pixel in float (unit), converted once; attenuation likewise.
        V3 l;
        F att_f = splat(1.0f);
        bool has_att = false;
        if (positional(i)) {
            const V3 d{splat(lt.position_eye[0]) - p_eye.x, splat(lt.position_eye[1]) - p_eye.y,
                       splat(lt.position_eye[2]) - p_eye.z};
            const F d2 = simd::max(dot(d, d), splat(kMinLength2));
            const F inv_len = splat(1.0f) / simd::sqrt(d2);
            l = scale(d, inv_len);
            if constexpr (has(pl::kFeatPerPixelAttenuation)) {
                if constexpr (has(pl::kFeatAttenuation)) {
                    att_f = splat(1.0f) / (splat(lt.k0) + splat(lt.k1) * (d2 * inv_len) + splat(lt.k2) * d2);
                    has_att = true;
                }
                if constexpr (has(pl::kFeatSpot)) {
                    if (lt.cos_cutoff > -1.0f) {
                        const V3 s{splat(lt.spot_direction_eye[0]), splat(lt.spot_direction_eye[1]),
                                   splat(lt.spot_direction_eye[2])};
                        const F c = -dot(l, s);
                        const F sp = pow_lanes(simd::max(c, splat(0.0f)), lt.spot_exponent);
                        att_f = att_f * simd::select(c >= splat(lt.cos_cutoff), sp, splat(0.0f));
                        has_att = true;
                    }
                }
            } else if (kLay.atten[i] >= 0) {
                att_f = load_v(in, kLay.atten[i]);
                has_att = true;
            }
        } else {
            l = {splat(lt.position_eye[0]), splat(lt.position_eye[1]), splat(lt.position_eye[2])};
        }
        P lh[3];
        if (dc.constant_lh[i]) {
            for (int c = 0; c < 3; ++c) lh[c] = dc.lh[i][c];
        } else if constexpr (kCube) {
            I lb[3], hb[3];
            cube_bytes_hot(uu, l, lb);
            cube_bytes_hot(uu, add(l, view), hb);
            for (int c = 0; c < 3; ++c) lh[c] = pair(lb[c] + lb[c] - splat_i(255), hb[c] + hb[c] - splat_i(255));
        } else {
            const I l0[3] = {to_rc(l.x), to_rc(l.y), to_rc(l.z)};
            rc_newton_lh(l0, v0, lh);
        }
        P ss = ps(255);
        if constexpr (has(pl::kFeatSelfShadow)) {
            // x8 (x4 then x2) of n_geometric . L, from the other half of (n_eye . L | n_geometric . L).
            P ll[3];
            for (int c = 0; c < 3; ++c) ll[c] = dup_lo(lh[c]);
            ss = dup_lo(p_clamp_u(simd::sll<3>(simd::swap_halves(p_dot3(nh, ll)))));
        }
        const I att = has_att ? to_rc_u(att_f) : splat_i(255);
        rc_light<has(pl::kFeatSpecular), has(pl::kFeatSelfShadow)>(n, lh, ss, has_att ? &att : nullptr, dc.k[i],
                                                                   dc.exponent, acc);
    }
    I tex[4] = {splat_i(0), splat_i(0), splat_i(0), splat_i(0)};
    if constexpr (has(pl::kFeatBaseTexture)) rc_fetch<Deriv>(uu, uu.base_texture, uu.base_texture_mips, in, kLay.uv, tex);
    const I packed = rc_finish<has(pl::kFeatBaseTexture), has(pl::kFeatSeparateSpecular)>(acc, dc.alpha, tex);
    simd::store(reinterpret_cast<std::int32_t*>(out.rgba8), packed);
}

// The GeForce2 register-combiner program (surface-local; the texel-matrix path is
// shade_combiners_tm): N from the map
// (expand_normal), L and H renormalised by the combiner Newton step or the cube map,
// dot3, self-shadowing by x8 scale and clamp, specular by repeated squaring, final
// combiner for the decal and the colour sum. Integers only after the varyings.
template <pl::VariantCode Code, bool Deriv, class B>
PIXLIT_PP_SHADE_INLINE inline void shade_combiners(const pl::KernelUniforms& uu, const RcDraw& dc, const B& in, Out& out) {
constexpr pl::VariantKey K = pl::decode(Code);
constexpr pl::VaryingLayout kLay = pl::detail::layout_for(K);
constexpr auto has = [](std::uint16_t f) { return (K.features & f) != 0; };
constexpr auto positional = [](int i) { return ((K.positional_mask >> i) & 1) != 0; };
    if constexpr (K.path == pl::Path::texel_matrix) {
        shade_combiners_tm<Code, Deriv, B>(uu, dc, in, out);
        return;
    }
    P n[3];
    if constexpr (has(pl::kFeatNormalMap)) {
        I b[4];
        rc_fetch<Deriv>(uu, uu.normal_map, uu.normal_map_mips, in, kLay.uv, b);
        for (int c = 0; c < 3; ++c) {
            const I e = b[c] + b[c] - splat_i(255);
            n[c] = pair(e, e);
        }
    } else {
        n[0] = ps(0);
        n[1] = ps(0);
        n[2] = ps(255);
    }
    const V3 view_f = load_v3(in, kLay.view);
    I v0[3] = {splat_i(0), splat_i(0), splat_i(0)};
    if constexpr (K.rung != pl::Rung::register_combiners) {
        v0[0] = to_rc(view_f.x);
        v0[1] = to_rc(view_f.y);
        v0[2] = to_rc(view_f.z);
    }
    P acc[3] = {dc.base[0], dc.base[1], dc.base[2]};
    for (int i = 0; i < K.light_count; ++i) {
        const V3 l_f = load_v3(in, kLay.light[i]);
        P lh[3];
        if constexpr (K.rung == pl::Rung::register_combiners) {
            I lb[3], hb[3];
            cube_bytes_hot(uu, l_f, lb);
            cube_bytes_hot(uu, add(l_f, view_f), hb);
            for (int c = 0; c < 3; ++c) lh[c] = pair(lb[c] + lb[c] - splat_i(255), hb[c] + hb[c] - splat_i(255));
        } else {
            const I l0[3] = {to_rc(l_f.x), to_rc(l_f.y), to_rc(l_f.z)};
            rc_newton_lh(l0, v0, lh);
        }
        P ss = ps(255);
        if constexpr (has(pl::kFeatSelfShadow)) ss = dup_lo(p_clamp_u(simd::sll<3>(lh[2])));   // x4 then x2
        I att = splat_i(255);
        const bool has_att = positional(i) && kLay.atten[i] >= 0;
        if (has_att) att = to_rc_u(load_v(in, kLay.atten[i]));
        rc_light<has(pl::kFeatSpecular), has(pl::kFeatSelfShadow)>(n, lh, ss, has_att ? &att : nullptr, dc.k[i],
                                                                   dc.exponent, acc);
    }
    I tex[4] = {splat_i(0), splat_i(0), splat_i(0), splat_i(0)};
    if constexpr (has(pl::kFeatBaseTexture)) rc_fetch<Deriv>(uu, uu.base_texture, uu.base_texture_mips, in, kLay.uv, tex);
    const I packed = rc_finish<has(pl::kFeatBaseTexture), has(pl::kFeatSeparateSpecular)>(acc, dc.alpha, tex);
    simd::store(reinterpret_cast<std::int32_t*>(out.rgba8), packed);
}

// PerPixelShader's entry (kernel_body.inl): the per-draw constants per block. draw_variant
// (kernel_tu.inl) draws the integer rungs with CombinerShader instead, which computes them once.
template <pl::VariantCode Code>
inline void shade_combiners(const pl::KernelUniforms& uu, const Block& in, Out& out) {
    shade_combiners<Code, false>(uu, rc_prepare<Code>(uu), in, out);
}

// The raster's shader for the integer rungs: the uniforms and the per-draw constants.
// Deriv: the trilinear kernel (uv derivatives from the raster, fetch_bytes_mip).
template <pl::VariantCode Code, bool Deriv>
struct CombinerShader {
    static constexpr pl::VariantKey K = pl::decode(Code);
    static constexpr bool kWantsDerivatives = Deriv;
    static constexpr std::int32_t kDerivativeVaryings = pl::uv_slot(K.path) + 2;
    static constexpr pr::ColorOutput kOutput = pr::ColorOutput::rgba8;
    // As PerPixelShader's (draw_variant checks the draw's layout).
    static constexpr std::int32_t kVaryingCount = pl::detail::layout_for(K).count;
    static constexpr bool kReadsDepthW = false;
    static constexpr std::int32_t kFixedCount = 0;
    // The varyings from the raster's LazyBlock, formed where the program reads them (the same
    // floats as the FragmentBlock's: traverse.inl's varying_value and varying_derivative).
    static constexpr bool kLazyVaryings = true;
    const pl::KernelUniforms* u;
    RcDraw dc;
    // Forced inline into the row loop (SIMD kernels), as PerPixelShader's: as a call the
    // LazyBlock goes through memory and each varying is formed from it there.
    template <class B>
    PIXLIT_PP_SHADE_INLINE void shade(const B& in, Out& out) const {
        shade_combiners<Code, Deriv, B>(*u, dc, in, out);
    }
};

// ---- test hooks (integer_rungs.h): this ISA's lane code on plain arrays -------------------

template <bool kSpecular, bool kSelfShadow, bool kBaseTexture, bool kSeparateSpecular>
inline void rc_hook_block(const pl::detail::RcHookCase& c, std::int32_t first, std::uint32_t* rgba) {
    // Lane i reads pixel min(first + i, count - 1): the tail repeats the last pixel.
    const auto load3 = [&](const std::int32_t* base, std::int32_t pixel_stride, I v[3]) {
        alignas(32) std::int32_t t[3][kN];
        for (int i = 0; i < kN; ++i) {
            std::int32_t p = first + i;
            if (p > c.count - 1) p = c.count - 1;
            for (int k = 0; k < 3; ++k) t[k][i] = base[static_cast<std::size_t>(p) * static_cast<std::size_t>(pixel_stride) + static_cast<std::size_t>(k)];
        }
        for (int k = 0; k < 3; ++k) v[k] = simd::load_i32(t[k]);
    };
    const auto load1 = [&](const std::int32_t* base, std::int32_t stride, std::int32_t k) {
        alignas(32) std::int32_t t[kN];
        for (int i = 0; i < kN; ++i) {
            std::int32_t p = first + i;
            if (p > c.count - 1) p = c.count - 1;
            t[i] = base[static_cast<std::size_t>(p) * static_cast<std::size_t>(stride) + static_cast<std::size_t>(k)];
        }
        return simd::load_i32(t);
    };
    const std::size_t per_light = static_cast<std::size_t>(c.count);
    I n32[3];
    load3(c.n, 3, n32);
    P n[3];
    for (int k = 0; k < 3; ++k) n[k] = pair(n32[k], n32[k]);
    I v0[3] = {splat_i(0), splat_i(0), splat_i(0)};
    if (c.newton) load3(c.vh, 3, v0);
    P acc[3] = {pair(c.base[0], 0), pair(c.base[1], 0), pair(c.base[2], 0)};
    for (int li = 0; li < c.light_count; ++li) {
        const std::size_t lo = static_cast<std::size_t>(li) * per_light;
        I l32[3];
        load3(c.l + lo * 3u, 3, l32);
        P lh[3];
        if (c.newton) {
            rc_newton_lh(l32, v0, lh);
        } else {
            I h32[3];
            load3(c.vh + lo * 3u, 3, h32);
            for (int k = 0; k < 3; ++k) lh[k] = pair(l32[k], h32[k]);
        }
        P ss = ps(255);
        if constexpr (kSelfShadow) ss = dup_lo(p_clamp_u(simd::sll<3>(lh[2])));
        I att = splat_i(255);
        if (c.attenuated[li]) att = load1(c.att + lo, 1, 0);
        const RcLightConst k = rc_light_const(c.amb[li], c.dif[li], c.spc[li]);
        rc_light<kSpecular, kSelfShadow>(n, lh, ss, c.attenuated[li] ? &att : nullptr, k, c.exponent, acc);
    }
    I tex[4] = {splat_i(0), splat_i(0), splat_i(0), splat_i(0)};
    if constexpr (kBaseTexture)
        for (int k = 0; k < 4; ++k) tex[k] = load1(c.tex, 4, k);
    alignas(32) std::int32_t o[kN];
    simd::store(o, rc_finish<kBaseTexture, kSeparateSpecular>(acc, splat_i(c.alpha), tex));
    for (int i = 0; i < kN && first + i < c.count; ++i) rgba[first + i] = static_cast<std::uint32_t>(o[i]);
}

template <bool kSpecular, bool kSelfShadow>
inline void rc_hook_finish_switch(const pl::detail::RcHookCase& c, std::int32_t first, std::uint32_t* rgba) {
    if (!c.base_texture) rc_hook_block<kSpecular, kSelfShadow, false, false>(c, first, rgba);
    else if (c.separate_specular) rc_hook_block<kSpecular, kSelfShadow, true, true>(c, first, rgba);
    else rc_hook_block<kSpecular, kSelfShadow, true, false>(c, first, rgba);
}

void rc_program_hook(const pl::detail::RcHookCase& c, std::uint32_t* rgba) noexcept {
    for (std::int32_t first = 0; first < c.count; first += kN) {
        if (c.specular && c.self_shadow) rc_hook_finish_switch<true, true>(c, first, rgba);
        else if (c.specular) rc_hook_finish_switch<true, false>(c, first, rgba);
        else if (c.self_shadow) rc_hook_finish_switch<false, true>(c, first, rgba);
        else rc_hook_finish_switch<false, false>(c, first, rgba);
    }
}

void rc_ops_hook(const std::int16_t* a, const std::int16_t* b, const std::int16_t* c, std::int32_t count,
                 std::int16_t* out) noexcept {
    constexpr std::int32_t kW = 2 * kN;   // I16 lanes
    constexpr int kRcOpsOutputs = pl::detail::kRcOpsOutputs;
    constexpr std::size_t kOuts = static_cast<std::size_t>(kRcOpsOutputs);
    for (std::int32_t first = 0; first < count; first += kW) {
        alignas(32) std::int16_t in[3][kW];
        for (std::int32_t i = 0; i < kW; ++i) {
            const std::size_t p = static_cast<std::size_t>(first + i < count ? first + i : count - 1);
            const std::size_t li = static_cast<std::size_t>(i);
            in[0][li] = a[p];
            in[1][li] = b[p];
            in[2][li] = c[p];
        }
        const P va = simd::load_i16(in[0]), vb = simd::load_i16(in[1]), vc = simd::load_i16(in[2]);
        const P v[3] = {va, vb, vc};
        P nt[3];
        p_newton(v, nt);
        const P r[kRcOpsOutputs] = {p_mul(va, vb), p_mul_u(simd::abs(va), simd::abs(vb)), p_half(va + vb),
                                    p_dot3(v, v), nt[0], nt[1], nt[2]};
        for (int k = 0; k < kRcOpsOutputs; ++k) {
            alignas(32) std::int16_t o[kW];
            simd::store(o, r[k]);
            for (std::int32_t i = 0; i < kW && first + i < count; ++i)
                out[static_cast<std::size_t>(first + i) * kOuts + static_cast<std::size_t>(k)] = o[static_cast<std::size_t>(i)];
        }
    }
}

void cube_lookup_hook(const std::uint8_t* texels, std::int32_t face_size, bool bilinear, const float* xyz,
                      std::int32_t count, std::uint8_t* rgb) noexcept {
    pl::KernelUniforms u;
    u.cube_texels = texels;
    u.cube_size = face_size;
    u.cube_filter = bilinear ? pl::cube::Filter::bilinear : pl::cube::Filter::nearest;
    for (std::int32_t first = 0; first < count; first += kN) {
        alignas(32) float t[3][kN];
        for (int i = 0; i < kN; ++i) {
            const std::int32_t p = first + i < count ? first + i : count - 1;
            for (int k = 0; k < 3; ++k) t[k][i] = xyz[static_cast<std::size_t>(p) * 3u + static_cast<std::size_t>(k)];
        }
        I b[3];
        cube_bytes(u, V3{simd::load_f32(t[0]), simd::load_f32(t[1]), simd::load_f32(t[2])}, b);
        alignas(32) std::int32_t o[3][kN];
        for (int k = 0; k < 3; ++k) simd::store(o[k], b[k]);
        for (int i = 0; i < kN && first + i < count; ++i)
            for (int k = 0; k < 3; ++k)
                rgb[static_cast<std::size_t>(first + i) * 3u + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(o[k][i]);
    }
}

void nearest_hook(const pl::KernelTexture& t, const float* uv, std::int32_t count, std::uint32_t* texels) noexcept {
    const DimsSplat d{tex_dims(t)};
    for (std::int32_t first = 0; first < count; first += kN) {
        alignas(32) float u[kN], v[kN];
        for (int i = 0; i < kN; ++i) {
            const std::size_t p = static_cast<std::size_t>(first + i < count ? first + i : count - 1);
            u[i] = uv[p * 2u];
            v[i] = uv[p * 2u + 1u];
        }
        alignas(32) std::int32_t out[kN];
        simd::store(out, nearest_texels(t, d, simd::load_f32(u), simd::load_f32(v)));
        for (int i = 0; i < kN && first + i < count; ++i)
            texels[static_cast<std::size_t>(first + i)] = static_cast<std::uint32_t>(out[i]);
    }
}

void trilinear_hook(const pl::KernelMips& m, const float* uvd, std::int32_t count, std::int32_t* bytes,
                    float* floats) noexcept {
    for (std::int32_t first = 0; first < count; first += kN) {
        Block in;
        in.mask = 0;
        for (int i = 0; i < kN; ++i) {
            const std::int32_t p = first + i < count ? first + i : count - 1;
            if (first + i < count) in.mask |= 1u << i;
            const float* q = uvd + static_cast<std::size_t>(p) * 6u;
            const std::size_t li = static_cast<std::size_t>(i);
            in.v[0][li] = q[0];
            in.v[1][li] = q[1];
            in.dvdx[0][li] = q[2];
            in.dvdx[1][li] = q[3];
            in.dvdy[0][li] = q[4];
            in.dvdy[1][li] = q[5];
        }
        I b[4];
        F f[4];
        fetch_bytes_mip(m, in, 0, load_v(in, 0), load_v(in, 1), b);
        fetch_float_mip<4>(m, in, 0, load_v(in, 0), load_v(in, 1), f);
        alignas(32) std::int32_t ob[4][kN];
        alignas(32) float of[4][kN];
        for (int k = 0; k < 4; ++k) {
            simd::store(ob[k], b[k]);
            simd::store(of[k], f[k]);
        }
        for (int i = 0; i < kN && first + i < count; ++i)
            for (int k = 0; k < 4; ++k) {
                const std::size_t o = static_cast<std::size_t>(first + i) * 4u + static_cast<std::size_t>(k);
                bytes[o] = ob[k][i];
                floats[o] = of[k][i];
            }
    }
}
