// Which SIMD kernels this build contains and which of them the running CPU can execute.
// x86: detected once with CPUID (and XGETBV for AVX state); Arm: fixed by the build flags.
#ifndef PIXLIT_PLATFORM_CPU_H
#define PIXLIT_PLATFORM_CPU_H

#include <cstdint>

#include "pixlit/config.h"

namespace pixlit {

// avx512: x86-64-v4 (AVX-512 F, BW, DQ, VL), the lanes of simd_avx512.h. Only the per-pixel
// kernels have an avx512 translation unit; everything else runs its avx2 code on such a CPU
// (isa_supported(Isa::avx2) is true wherever isa_supported(Isa::avx512) is).
enum class Isa : std::uint8_t { scalar = 0, sse2 = 1, avx2 = 2, neon = 3, avx512 = 4 };
inline constexpr int kIsaCount = 5;

const char* isa_name(Isa isa) noexcept;

// True when this build compiled kernels for isa (scalar always).
constexpr bool isa_compiled(Isa isa) noexcept {
    switch (isa) {
        case Isa::scalar: return true;
        case Isa::sse2: return PIXLIT_ENABLE_SSE2 != 0;
        case Isa::avx2: return PIXLIT_ENABLE_AVX2 != 0;
        case Isa::neon: return PIXLIT_ENABLE_NEON != 0;
        case Isa::avx512: return PIXLIT_ENABLE_AVX512 != 0;
    }
    return false;
}

// True when isa is compiled in and the CPU running this process can execute it, within the
// PIXLIT_FORCE_ISA cap below. The answer is computed on first use and cached in a
// function-local static (read-only afterwards, so two renderers may share it).
//
// PIXLIT_FORCE_ISA (environment, hosted builds only; read once, at the first call of any
// function here): scalar | sse2 | avx2 | avx512 | neon caps the answer for tests and
// benchmarks. The forced ISA, the ISAs it includes (avx512 includes avx2 and sse2, avx2
// includes sse2; avx2 excludes avx512) and scalar stay supported if
// the build and CPU have them; everything else reports false. Forcing an ISA never enables
// one that the CPU or build lacks (PIXLIT_FORCE_ISA=avx2 on a pre-AVX2 CPU gives sse2).
// Unset, empty or unrecognised values leave detection alone. Bare-metal builds ignore it.
bool isa_supported(Isa isa) noexcept;

// The widest ISA for which isa_supported() holds (avx512 before avx2). A dispatcher without
// an avx512 translation unit maps avx512 to avx2 explicitly.
Isa best_isa() noexcept;

// True when PIXLIT_FORCE_ISA held a recognised value (so isa_supported() may be capped).
bool isa_forced() noexcept;

}  // namespace pixlit

#endif
