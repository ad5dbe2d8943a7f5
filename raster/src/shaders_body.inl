// The per-ISA entry points of the shipped shaders (included by shaders_<isa>.cpp).
#include "pixlit/raster/traverse.inl"
#include "pixlit/raster/shaders.inl"

::pixlit::Status draw_flat(::pixlit::raster::Rasterizer& r, const ::pixlit::raster::DrawCall& c,
                           const ::pixlit::raster::FlatUniforms& u) noexcept {
    const FlatShader s(u);
    return r.draw(c, tile_kernel(s));
}

::pixlit::Status draw_varying_color(::pixlit::raster::Rasterizer& r,
                                    const ::pixlit::raster::DrawCall& c,
                                    const ::pixlit::raster::VaryingColorUniforms& u) noexcept {
    const VaryingColorShader s{&u};
    return r.draw(c, tile_kernel(s));
}
