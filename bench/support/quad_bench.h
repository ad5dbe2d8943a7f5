// What pixlit-bench-perpixel and pixlit-bench-llvmpipe share about the per-pixel quads: the
// --filter argument's meaning and the normal map's box-filtered mip chain that trilinear
// reads, so that both benchmarks draw the same texels.
#ifndef PIXLIT_BENCH_SUPPORT_QUAD_BENCH_H
#define PIXLIT_BENCH_SUPPORT_QUAD_BENCH_H

#include <cstdint>
#include <string>
#include <vector>

#include "pixlit/lighting/render.h"
#include "pixlit/lighting/sampling.h"

namespace pixlit::bench {

inline const char* filter_label(lighting::TexFilter f) {
    switch (f) {
        case lighting::TexFilter::nearest: return "nearest";
        case lighting::TexFilter::bilinear: return "bilinear";
        case lighting::TexFilter::trilinear: return "trilinear";
    }
    return "?";
}

// "both" is the two settings of the table (trilinear, then nearest); "bilinear" only
// where the caller offers it. False for anything else.
inline bool parse_filters(const std::string& arg, bool allow_bilinear, std::vector<lighting::TexFilter>* out) {
    using lighting::TexFilter;
    if (arg == "both") *out = {TexFilter::trilinear, TexFilter::nearest};
    else if (arg == "trilinear") *out = {TexFilter::trilinear};
    else if (arg == "nearest") *out = {TexFilter::nearest};
    else if (arg == "bilinear" && allow_bilinear) *out = {TexFilter::bilinear};
    else return false;
    return true;
}

// The normal map's chain with normal-map content (renormalised per level), in memory owned
// here: the chain's views point into `mem`, so a NormalMapChain is not copied or moved once
// built.
struct NormalMapChain {
    std::vector<std::uint32_t> mem;
    MipChain chain;
    NormalMapChain() = default;
    NormalMapChain(const NormalMapChain&) = delete;
    NormalMapChain& operator=(const NormalMapChain&) = delete;

    Status build(const TextureView& nm) {
        mem.assign((mip_chain_bytes(nm.width, nm.height, nm.format) + 3u) / 4u + 1u, 0u);
        return build_mip_chain(nm, mem.data(), mem.size() * 4u, MipContent::normal_map, &chain);
    }
};

}  // namespace pixlit::bench

#endif
