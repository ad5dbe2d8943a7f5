// The Gouraud shader body, included inside an ISA namespace after traverse.inl (no #include
// here: the raster's per-ISA rules). C = clamp(C_pri + C_sec) per pixel.
struct GouraudShader {
    const ::pixlit::gl::GouraudUniforms* u;
    static constexpr bool kWantsDerivatives = false;
    static constexpr ::pixlit::raster::ColorOutput kOutput = ::pixlit::raster::ColorOutput::float_rgba;

    void shade(const ::pixlit::raster::FragmentBlock<simd::kLanes>& in,
               ::pixlit::raster::ColorBlock<simd::kLanes>& out) const {
        const int base = (u->two_side && !in.front_facing) ? ::pixlit::gl::kGouraudVaryings : 0;
        const simd::F32 zero = simd::set1_f32(0.0f), one = simd::set1_f32(1.0f);
        float* dst[4] = {out.r, out.g, out.b, out.a};
        for (int c = 0; c < 4; ++c) {
            simd::F32 v = simd::load_f32(in.v[base + c]);
            if (u->separate_specular && c < 3) v = v + simd::load_f32(in.v[base + 4 + c]);
            simd::store(dst[c], simd::min(simd::max(v, zero), one));
        }
    }
};

::pixlit::Status draw_gouraud(::pixlit::raster::Rasterizer& r, const ::pixlit::raster::DrawCall& c,
                              const ::pixlit::gl::GouraudUniforms& u) noexcept {
    const GouraudShader s{&u};
    return r.draw(c, tile_kernel(s));
}
