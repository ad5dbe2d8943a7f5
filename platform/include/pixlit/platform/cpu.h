// Which SIMD kernels this build contains and which of them the running CPU can execute.
// x86: detected once with CPUID (and XGETBV for AVX state); Arm: fixed by the build flags.
#ifndef PIXLIT_PLATFORM_CPU_H
#define PIXLIT_PLATFORM_CPU_H

#include <cstdint>

#include "pixlit/config.h"

namespace pixlit {

enum class Isa : std::uint8_t { scalar = 0, sse2 = 1, avx2 = 2, neon = 3 };
inline constexpr int kIsaCount = 4;

const char* isa_name(Isa isa) noexcept;

// True when this build compiled kernels for isa (scalar always).
constexpr bool isa_compiled(Isa isa) noexcept {
    switch (isa) {
        case Isa::scalar: return true;
        case Isa::sse2: return PIXLIT_ENABLE_SSE2 != 0;
        case Isa::avx2: return PIXLIT_ENABLE_AVX2 != 0;
        case Isa::neon: return PIXLIT_ENABLE_NEON != 0;
    }
    return false;
}

// True when isa is compiled in and the CPU running this process can execute it. The answer
// is computed on first use and cached in a function-local static (read-only afterwards, so
// two renderers may share it). PIXLIT_FORCE_ISA in the environment (host builds only) caps it.
bool isa_supported(Isa isa) noexcept;

// The widest ISA for which isa_supported() holds.
Isa best_isa() noexcept;

}  // namespace pixlit

#endif
