// The body of each kernel_<isa>.cpp after its ISA namespace opened and `simd` is defined.
#include "pixlit/raster/traverse.inl"
#include "kernel_body.inl"

namespace pp_tables {

template <::pixlit::lighting::VariantCode C>
::pixlit::Status draw_variant(::pixlit::raster::Rasterizer& r, const ::pixlit::raster::DrawCall& call,
                              const ::pixlit::lighting::KernelUniforms& u) {
    const pp_kernel::PerPixelShader<C> shader{&u};
    return r.draw(call, tile_kernel(shader));
}

// A plain array in a type of this ISA namespace: no std:: template is instantiated here
// that a baseline TU could share (simd.h's ODR rule).
template <std::size_t N>
struct Table {
    ::pixlit::lighting::detail::VariantEntry e[N > 0 ? N : 1];
};

template <std::size_t... I>
constexpr Table<sizeof...(I)> make_table(std::index_sequence<I...>) {
    return {{{::pixlit::lighting::detail::kCompiledSet.codes[I],
              &draw_variant<::pixlit::lighting::detail::kCompiledSet.codes[I]>}...}};
}

inline constexpr std::size_t kCount = ::pixlit::lighting::detail::kCompiledVariantCount;
inline constexpr auto kTable = make_table(std::make_index_sequence<kCount>{});

}  // namespace pp_tables
