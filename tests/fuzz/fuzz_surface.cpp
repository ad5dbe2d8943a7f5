// Fuzzes mesh and texture validation and texture sampling (pixlit/core/mesh.h,
// pixlit/core/texture.h, pixlit/lighting/sampling.h). Arrays are heap blocks of exactly the
// described size (ASan sees reads past them); mip chains are built into guarded memory.
// Properties:
//   - validate(mesh) is ok exactly when the harness's own check of the documented rules is
//     (null arrays, counts, multiple of 3, index range, NaN/Inf in any present array)
//   - validate(texture) rejects null data, sizes outside [1, kMaxTextureDimension], short or
//     odd-for-rgb565 strides, misaligned rgb565 data and unknown formats
//   - for a valid texture, sample() at any float UV (NaN, Inf, 1e30 included) returns finite
//     channels in [0, 1]; sample_fx at any Q16_16 UV does not crash
//   - build_mip_chain writes only inside its memory; mip_lod is finite in [-32, 32];
//     nearest_mip_level is a level of the chain; sample_mip at any lod is in [0, 1]
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include "fuzz_input.h"
#include "pixlit/core/mesh.h"
#include "pixlit/core/texture.h"
#include "pixlit/lighting/sampling.h"

namespace {

using namespace pixlit;
using pixlit::fuzz::fail;

std::unique_ptr<float[]> floats(fuzz::Input& in, std::size_t n, bool* any_bad) {
    if (n == 0) return nullptr;
    std::unique_ptr<float[]> a(new float[n]);
    const bool nasty = in.u8() % 4u == 0;
    for (std::size_t i = 0; i < n; ++i) {
        a[i] = nasty ? in.nasty_float(2.0f) : static_cast<float>(in.u8()) / 64.0f - 2.0f;
        if (!std::isfinite(a[i])) *any_bad = true;
    }
    return a;
}

void check_unit(const glm::vec4& c, const char* what) {
    for (int k = 0; k < 4; ++k)
        if (!(c[k] >= 0.0f && c[k] <= 1.0f)) fail(what, "channel not finite in [0, 1]");
}

void fuzz_mesh(fuzz::Input& in) {
    Mesh m;
    const std::uint32_t vc = static_cast<std::uint32_t>(in.range(0, 40));
    const std::uint8_t present = in.u8();
    bool non_finite = false;
    auto pos = floats(in, 3u * vc, &non_finite);
    bool nf_normals = false, nf_uvs = false, nf_tangents = false;
    auto nrm = (present & 1u) ? floats(in, 3u * vc, &nf_normals) : nullptr;
    auto uvs = (present & 2u) ? floats(in, 2u * vc, &nf_uvs) : nullptr;
    auto tan = (present & 4u) ? floats(in, 4u * vc, &nf_tangents) : nullptr;
    non_finite = non_finite || nf_normals || nf_uvs || nf_tangents;
    m.positions = (present & 0x80u) ? nullptr : pos.get();
    m.normals = nrm.get();
    m.uvs = uvs.get();
    m.tangents = tan.get();
    m.vertex_count = vc;
    m.index_type = (present & 8u) ? IndexType::u32 : IndexType::u16;
    const std::uint32_t ic = static_cast<std::uint32_t>((present & 0x40u) ? in.range(0, 60) : 3 * in.range(0, 20));
    std::unique_ptr<std::uint8_t[]> idx(ic ? new std::uint8_t[ic * (m.index_type == IndexType::u32 ? 4u : 2u)] : nullptr);
    bool out_of_range = false;
    for (std::uint32_t i = 0; i < ic; ++i) {
        std::uint32_t k = in.u8();
        if (k >= 0xF8u) k = in.u32();
        else if (vc) k %= vc;
        if (m.index_type == IndexType::u16) {
            const auto k16 = static_cast<std::uint16_t>(k);
            k = k16;
            std::memcpy(idx.get() + 2u * i, &k16, 2);
        } else {
            std::memcpy(idx.get() + 4u * i, &k, 4);
        }
        if (k >= vc) out_of_range = true;
    }
    m.indices = (present & 0x20u) && in.flag() ? nullptr : idx.get();
    m.index_count = ic;
    const std::uint32_t required = in.u8() & 0x0Fu;

    bool valid = m.positions != nullptr && m.indices != nullptr;
    if ((required & kMeshNormals) && !m.normals) valid = false;
    if ((required & kMeshUvs) && !m.uvs) valid = false;
    if ((required & kMeshTangents) && !m.tangents) valid = false;
    if ((required & kMeshColors) && !m.colors) valid = false;
    if (vc == 0 || ic == 0 || ic % 3u != 0) valid = false;
    if (out_of_range || non_finite) valid = false;
    const Status s = validate(m, required);
    if (valid && s != Status::ok) fail("validate(mesh) rejected a valid mesh", status_name(s));
    if (!valid && s == Status::ok) fail("validate(mesh) accepted an invalid mesh");
}

void fuzz_texture(fuzz::Input& in) {
    const std::uint8_t fsel = in.u8();
    const auto format = static_cast<TextureFormat>(fsel % 6u);   // 5: not a format
    const bool bad_format = fsel % 6u == 5u;
    const std::int32_t bpt = bad_format ? 4 : bytes_per_texel(format);
    const std::int32_t w = in.range(1, 40), h = in.range(1, 40);
    const std::int32_t pad = in.range(0, 5);
    const std::int32_t stride = w * bpt + pad;
    const std::size_t bytes = static_cast<std::size_t>(h - 1) * static_cast<std::size_t>(stride) +
                              static_cast<std::size_t>(w * bpt);
    // +1 so a misaligned view still has its bytes; the block is new[]-aligned.
    std::unique_ptr<std::uint8_t[]> block(new std::uint8_t[bytes + 1]);
    for (std::size_t i = 0; i < bytes + 1; ++i) block[i] = in.u8();
    const bool misalign = in.u8() % 8u == 0;
    TextureView t{block.get() + (misalign ? 1 : 0), w, h, stride, format};
    const std::uint8_t mut = in.u8();
    switch (mut % 12u) {
        case 0: t.data = nullptr; break;
        case 1: t.width = in.range(-4, 0); break;
        case 2: t.height = kMaxTextureDimension + in.range(1, 4); break;
        case 3: t.stride_bytes = w * bpt - in.range(1, 3); break;
        default: break;
    }
    bool valid = t.data != nullptr && !bad_format && t.width >= 1 && t.height >= 1 &&
                 t.width <= kMaxTextureDimension && t.height <= kMaxTextureDimension &&
                 t.stride_bytes >= t.width * bpt;
    if (format == TextureFormat::rgb565 && ((t.stride_bytes & 1) || misalign)) valid = false;
    const Status s = validate(t);
    if (valid && s != Status::ok) fail("validate(texture) rejected a valid texture", status_name(s));
    if (!valid && s == Status::ok) fail("validate(texture) accepted an invalid texture");
    if (s != Status::ok) return;

    const int samples = in.range(0, 12);
    for (int i = 0; i < samples; ++i) {
        Sampler sm;
        const std::uint8_t b = in.u8();
        sm.filter = static_cast<TextureFilter>(b & 1u);
        sm.wrap_u = static_cast<TextureWrap>((b >> 1) & 1u);
        sm.wrap_v = static_cast<TextureWrap>((b >> 2) & 1u);
        const float u = in.nasty_float(3.0f), v = in.nasty_float(3.0f);
        check_unit(sample(t, sm, u, v), "sample()");
        (void)sample_fx(t, sm, TexCoordFx::from_raw(in.i32()), TexCoordFx::from_raw(in.i32()));
    }

    // Mip chain into guarded memory (64 sentinel bytes each side).
    const std::uint8_t mc = in.u8();
    const MipContent content = (mc & 1u) ? MipContent::normal_map : MipContent::color;
    const std::size_t need = mip_chain_bytes(t.width, t.height, t.format);
    const std::size_t give = (mc & 2u) ? need - std::min<std::size_t>(need, in.u8()) : need;
    constexpr std::size_t kGuard = 64;
    std::vector<std::uint8_t> mem(give + 2 * kGuard + 4, 0x5Au);
    std::uint8_t* base = mem.data() + kGuard;
    base += (4u - reinterpret_cast<std::uintptr_t>(base) % 4u) % 4u;
    const std::size_t base_off = static_cast<std::size_t>(base - mem.data());
    MipChain chain;
    const Status ms = build_mip_chain(t, base, give, content, &chain);
    for (std::size_t i = 0; i < mem.size(); ++i)
        if ((i < base_off || i >= base_off + give) && mem[i] != 0x5Au)
            fail("build_mip_chain wrote outside its memory", status_name(ms));
    if (give < need && ms == Status::ok) fail("build_mip_chain ok with too little memory");
    const float lod = mip_lod(t.width, t.height, in.nasty_float(4.0f), in.nasty_float(4.0f),
                              in.nasty_float(4.0f), in.nasty_float(4.0f));
    if (!(lod >= -32.0f && lod <= 32.0f)) fail("mip_lod not finite in [-32, 32]");
    if (ms != Status::ok) return;
    if (chain.level_count < 1 || chain.level_count > kMaxMipLevels)
        fail("build_mip_chain level_count out of range");
    for (int i = 0; i < 4; ++i) {
        const float l = in.nasty_float(20.0f);
        const std::int32_t lv = nearest_mip_level(chain, l);
        if (lv < 0 || lv >= chain.level_count) fail("nearest_mip_level outside the chain");
        Sampler sm;
        sm.mip = static_cast<MipFilter>(in.u8() % 3u);
        check_unit(sample_mip(chain, sm, in.nasty_float(3.0f), in.nasty_float(3.0f), l),
                   "sample_mip()");
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    fuzz::Input in(data, size);
    if (in.flag()) fuzz_mesh(in);
    else fuzz_texture(in);
    return 0;
}
