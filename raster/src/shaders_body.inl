// The per-ISA entry points of the shipped shaders (included by shaders_<isa>.cpp).
#include "pixlit/raster/traverse.inl"
#include "pixlit/raster/shaders.inl"

// FlatShader declaring its colour uniform (traverse.inl, UniformColor): the raster paints
// it during the depth pass into 32-bit views, with the bytes of FlatShader::shade().
struct FlatPaintShader : FlatShader {
    using FlatShader::FlatShader;
    static constexpr bool kUniformColor = true;
    std::uint32_t uniform_rgba8() const { return packed; }
};

::pixlit::Status draw_flat(::pixlit::raster::Rasterizer& r, const ::pixlit::raster::DrawCall& c,
                           const ::pixlit::raster::FlatUniforms& u) noexcept {
    const FlatPaintShader s(u);
    return r.draw(c, tile_kernel(s));
}

::pixlit::Status draw_varying_color(::pixlit::raster::Rasterizer& r,
                                    const ::pixlit::raster::DrawCall& c,
                                    const ::pixlit::raster::VaryingColorUniforms& u) noexcept {
    const VaryingColorShader s{&u};
    return r.draw(c, tile_kernel(s));
}
