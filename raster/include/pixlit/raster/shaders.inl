// Bodies of the shaders that ship with the raster (uniforms and entry points: shaders.h).
// Include inside an ISA namespace after traverse.inl (same rules: no #include here).

struct FlatShader {
    const ::pixlit::raster::FlatUniforms* u;
    static constexpr bool kWantsDerivatives = false;
    static constexpr ::pixlit::raster::ColorOutput kOutput = ::pixlit::raster::ColorOutput::rgba8;
    std::uint32_t packed = 0;   // the uniform colour, packed once per draw

    explicit FlatShader(const ::pixlit::raster::FlatUniforms& uniforms) : u(&uniforms) {
        std::uint32_t p = 0;
        for (int c = 0; c < 4; ++c) {
            // round(clamp(x) * 255), the same rounding as the float path of traverse.inl.
            const float x = raster_traverse::clamp_unit(uniforms.rgba[c]);
            p |= static_cast<std::uint32_t>(static_cast<std::int32_t>(x * 255.0f + 0.5f)) << (8 * c);
        }
        packed = p;
    }

    void shade(const ::pixlit::raster::FragmentBlock<simd::kLanes>& /*in*/,
               ::pixlit::raster::ColorBlock<simd::kLanes>& out) const {
        simd::store(reinterpret_cast<std::int32_t*>(out.rgba8),
                    simd::set1_i32(static_cast<std::int32_t>(packed)));
    }
};

struct VaryingColorShader {
    const ::pixlit::raster::VaryingColorUniforms* u;
    static constexpr bool kWantsDerivatives = false;
    static constexpr ::pixlit::raster::ColorOutput kOutput = ::pixlit::raster::ColorOutput::float_rgba;

    void shade(const ::pixlit::raster::FragmentBlock<simd::kLanes>& in,
               ::pixlit::raster::ColorBlock<simd::kLanes>& out) const {
        if (u->show_depth) {
            const simd::F32 z = simd::load_f32(in.z);
            simd::store(out.r, z);
            simd::store(out.g, z);
            simd::store(out.b, z);
            simd::store(out.a, simd::set1_f32(1.0f));
            return;
        }
        float* dst[4] = {out.r, out.g, out.b, out.a};
        for (std::int32_t c = 0; c < 4; ++c) {
            const std::int32_t k = u->first + c;
            const simd::F32 v = (k >= 0 && k < in.varying_count)
                                    ? simd::load_f32(in.v[k])
                                    : simd::set1_f32(c == 3 ? 1.0f : 0.0f);
            simd::store(dst[c], v);
        }
    }
};
