// The body of each kernel_<isa>.cpp after its ISA namespace opened and `simd` is defined.
#include "pixlit/raster/traverse.inl"
#include "kernel_body.inl"

namespace pp_tables {

// The uniforms are copied so that the shader's per-draw constants (prepare()) live next to
// them; trilinear draws of textured variants with mipmaps take the kernel that receives uv
// derivatives (the others do not pay for the raster's derivative work).
template <::pixlit::lighting::VariantCode C>
::pixlit::Status draw_variant(::pixlit::raster::Rasterizer& r, const ::pixlit::raster::DrawCall& call,
                              const ::pixlit::lighting::KernelUniforms& u) {
    namespace pl = ::pixlit::lighting;
    using Plain = pp_kernel::PerPixelShader<C, false>;
    // The kernels read the variant's layout as compile-time slots (PerPixelShader::kLay):
    // a draw laid out otherwise is refused rather than read at the wrong slots.
    constexpr pl::VaryingLayout kLay = Plain::kLay;
    const pl::VaryingLayout& lay = u.layout;
    bool same = lay.count == kLay.count && lay.uv == kLay.uv && lay.view == kLay.view &&
                lay.position == kLay.position && lay.frame == kLay.frame && lay.primary == kLay.primary &&
                lay.secondary == kLay.secondary && call.vertices.varying_count == kLay.count;
    for (int i = 0; i < pl::kMaxPerPixelLights; ++i)
        same = same && lay.light[i] == kLay.light[i] && lay.half[i] == kLay.half[i] && lay.atten[i] == kLay.atten[i];
    if (!same) return ::pixlit::Status::invalid_value;
    pp_kernel::PreparedUniforms local;
    static_cast<pl::KernelUniforms&>(local) = u;
    Plain::prepare(local);
    constexpr bool kTextured = (Plain::K.features & (pl::kFeatNormalMap | pl::kFeatBaseTexture)) != 0;
    const bool mipped = (Plain::has(pl::kFeatNormalMap) && local.normal_map_mips.count > 1) ||
                        (Plain::has(pl::kFeatBaseTexture) && local.base_texture_mips.count > 1);
    const bool trilinear = kTextured && local.filter == pl::TexFilter::trilinear && mipped;
    if constexpr (Plain::kInt) {
        // The integer rungs: their own shader with the per-draw constants of the combiner
        // program (kernel_combiners.inl); trilinear draws take its derivative kernel.
        if (trilinear) {
            const pp_kernel::CombinerShader<C, true> shader{&local, pp_kernel::rc_prepare<C>(local)};
            return r.draw(call, tile_kernel(shader));
        }
        const pp_kernel::CombinerShader<C, false> shader{&local, pp_kernel::rc_prepare<C>(local)};
        return r.draw(call, tile_kernel(shader));
    } else if constexpr (kTextured) {
        if (trilinear) {
            const pp_kernel::PerPixelShader<C, true> shader{&local};
            return r.draw(call, tile_kernel(shader));
        }
    }
    const Plain shader{&local};
    return r.draw(call, tile_kernel(shader));
}

// A plain array in a type of this ISA namespace: no std:: template is instantiated here
// that a baseline TU could share (simd.h's ODR rule).
template <std::size_t N>
struct Table {
    ::pixlit::lighting::detail::VariantEntry e[N > 0 ? N : 1];
};

// Entry I of this part's table: the kernel if this part holds variant I (kernel_part.h), else
// the code with a null draw (no instantiation).
template <std::size_t I>
constexpr ::pixlit::lighting::detail::VariantEntry entry() {
    constexpr ::pixlit::lighting::VariantCode code = ::pixlit::lighting::detail::kCompiledSet.codes[I];
    if constexpr (I % PIXLIT_KERNEL_PARTS == PIXLIT_KERNEL_PART) return {code, &draw_variant<code>};
    else return {code, nullptr};
}

template <std::size_t... I>
constexpr Table<sizeof...(I)> make_table(std::index_sequence<I...>) {
    return {{entry<I>()...}};
}

inline constexpr std::size_t kCount = ::pixlit::lighting::detail::kCompiledVariantCount;
inline constexpr auto kTable = make_table(std::make_index_sequence<kCount>{});

}  // namespace pp_tables
