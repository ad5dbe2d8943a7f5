// The register-combiner rungs in lanes: the twin of combiners.h's arithmetic and the
// GeForce2 combiner program. Included by kernel_body.inl inside pp_kernel, after the
// texture fetches and kernel_cube.inl. No #include here.

// ---- register-combiner arithmetic in lanes (the twin of combiners.h) ----------------------

inline I rc_clamp_s(I v) { return simd::min(simd::max(v, splat_i(-255)), splat_i(255)); }
inline I rc_clamp_u(I v) { return simd::min(simd::max(v, splat_i(0)), splat_i(255)); }
inline I rc_div255(I p) {
    const I t = p + splat_i(128);
    return simd::sra<8>(t + simd::sra<8>(t));
}
inline I rc_mul(I a, I b) {
    const I m = rc_div255(simd::mullo(simd::abs(a), simd::abs(b)));
    return simd::select((a ^ b) < splat_i(0), -m, m);
}
inline I rc_mul_u(I a, I b) { return rc_div255(simd::mullo(a, b)); }   // both >= 0
inline I rc_dot3(const I a[3], const I b[3]) {
    return rc_clamp_s((rc_mul(a[0], b[0]) + rc_mul(a[1], b[1])) + rc_mul(a[2], b[2]));
}
inline I rc_half(I v) {   // OutScale::half: round half away from zero
    const I m = simd::sra<1>(simd::abs(v) + splat_i(1));
    return simd::select(v < splat_i(0), -m, m);
}
inline void rc_newton(const I v[3], I out[3]) {
    const I d = rc_clamp_u(rc_dot3(v, v));
    const I one_minus_d = splat_i(255) - d;
    for (int c = 0; c < 3; ++c) out[c] = rc_clamp_s(v[c] + rc_clamp_s(rc_half(rc_mul(v[c], one_minus_d))));
}
inline I to_rc(F x) { return rc_clamp_s(simd::round_i32(x * splat(255.0f))); }
inline I to_rc_u(F x) { return rc_clamp_u(simd::round_i32(x * splat(255.0f))); }

inline I rc_pow(I x, std::int32_t e) {   // e: reachable exponent, uniform; spec_pow's twin
    I result = splat_i(255), base = x;
    bool have = false;
    while (e > 0) {
        if (e & 1) {
            result = have ? rc_mul_u(result, base) : base;
            have = true;
        }
        e >>= 1;
        if (e > 0) base = rc_mul_u(base, base);
    }
    return result;
}

// The GeForce2 register-combiner program (surface-local only): N from the map
// (expand_normal), L and H renormalised by the combiner Newton step or the cube map,
// dot3, self-shadowing by x8 scale and clamp, specular by repeated squaring, final
// combiner for the decal and the colour sum. Integers only after the varyings.
template <pl::VariantCode Code>
inline void shade_combiners(const pl::KernelUniforms& uu, const Block& in, Out& out) {
constexpr pl::VariantKey K = pl::decode(Code);
constexpr auto has = [](std::uint16_t f) { return (K.features & f) != 0; };
constexpr auto positional = [](int i) { return ((K.positional_mask >> i) & 1) != 0; };
    I n[3];
    if constexpr (has(pl::kFeatNormalMap)) {
        I b[4];
        fetch_bytes(uu.normal_map, uu.filter, load_v(in, uu.layout.uv), load_v(in, uu.layout.uv + 1), b);
        for (int c = 0; c < 3; ++c) n[c] = b[c] + b[c] - splat_i(255);
    } else {
        n[0] = splat_i(0);
        n[1] = splat_i(0);
        n[2] = splat_i(255);
    }
    const V3 view_f = load_v3(in, uu.layout.view);
    I view[3];
    if constexpr (K.rung == pl::Rung::register_combiners) {
        I b[3];
        cube_bytes(uu, view_f, b);
        for (int c = 0; c < 3; ++c) view[c] = b[c] + b[c] - splat_i(255);
    } else {
        const I v0[3] = {to_rc(view_f.x), to_rc(view_f.y), to_rc(view_f.z)};
        rc_newton(v0, view);
    }
    I pri[3] = {splat_i(uu.rc_base[0]), splat_i(uu.rc_base[1]), splat_i(uu.rc_base[2])};
    I sec[3] = {splat_i(0), splat_i(0), splat_i(0)};
    const std::int32_t e = pl::rc::reachable_exponent(uu.rc_exponent, uu.budget);
    for (int i = 0; i < K.light_count; ++i) {
        const pl::KernelLight& lt = uu.light[i];
        const V3 l_f = load_v3(in, uu.layout.light[i]);
        I l[3], h[3];
        if constexpr (K.rung == pl::Rung::register_combiners) {
            I b[3];
            cube_bytes(uu, l_f, b);
            for (int c = 0; c < 3; ++c) l[c] = b[c] + b[c] - splat_i(255);
            cube_bytes(uu, add(l_f, view_f), b);
            for (int c = 0; c < 3; ++c) h[c] = b[c] + b[c] - splat_i(255);
        } else {
            const I l0[3] = {to_rc(l_f.x), to_rc(l_f.y), to_rc(l_f.z)};
            rc_newton(l0, l);
            // (L + V) / 2 is cos(angle / 2) long: two Newton steps bring it back.
            I h0[3], h1[3];
            for (int c = 0; c < 3; ++c) h0[c] = rc_clamp_s(rc_half(l[c] + view[c]));
            rc_newton(h0, h1);
            rc_newton(h1, h);
        }
        const I ndl = rc_dot3(n, l);
        I diff = rc_clamp_u(ndl);
        I ss = splat_i(255);
        if constexpr (has(pl::kFeatSelfShadow)) ss = rc_clamp_u(simd::sll<3>(l[2]));   // x4 then x2
        diff = rc_mul_u(diff, ss);
        I att = splat_i(255);
        if (positional(i) && uu.layout.atten[i] >= 0) att = to_rc_u(load_v(in, uu.layout.atten[i]));
        I spec = splat_i(0);
        if constexpr (has(pl::kFeatSpecular)) {
            spec = rc_pow(rc_clamp_u(rc_dot3(n, h)), e);
            spec = simd::select(ndl > splat_i(0), rc_mul_u(rc_mul_u(spec, ss), att), splat_i(0));
        }
        for (int c = 0; c < 3; ++c) {
            const I lit = rc_clamp_u(splat_i(lt.rc_ambient[c]) + rc_mul_u(diff, splat_i(lt.rc_diffuse[c])));
            pri[c] = rc_clamp_u(pri[c] + rc_mul_u(att, lit));
            if constexpr (has(pl::kFeatSpecular))
                sec[c] = rc_clamp_u(sec[c] + rc_mul_u(spec, splat_i(lt.rc_specular[c])));
        }
    }
    I alpha = splat_i(uu.rc_alpha);
    I rgb[3];
    if constexpr (has(pl::kFeatBaseTexture)) {
        I tex[4];
        fetch_bytes(uu.base_texture, uu.filter, load_v(in, uu.layout.uv), load_v(in, uu.layout.uv + 1), tex);
        for (int c = 0; c < 3; ++c) {
            // Final combiner A*B + (1-A)*C + D with A = colour, B = texel, C = 0, D = spec.
            if constexpr (has(pl::kFeatSeparateSpecular)) rgb[c] = rc_clamp_u(rc_mul_u(pri[c], tex[c]) + sec[c]);
            else rgb[c] = rc_mul_u(rc_clamp_u(pri[c] + sec[c]), tex[c]);
        }
        alpha = rc_mul_u(alpha, tex[3]);
    } else {
        for (int c = 0; c < 3; ++c) rgb[c] = rc_clamp_u(pri[c] + sec[c]);
    }
    const I packed = rgb[0] | simd::sll<8>(rgb[1]) | simd::sll<16>(rgb[2]) | simd::sll<24>(alpha);
    simd::store(reinterpret_cast<std::int32_t*>(out.rgba8), packed);
}
