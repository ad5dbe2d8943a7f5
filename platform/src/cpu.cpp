#include "pixlit/platform/cpu.h"

#if PIXLIT_ENABLE_SSE2 || PIXLIT_ENABLE_AVX2
#include <cpuid.h>
#endif
#if !PIXLIT_BARE_METAL
#include <cstdlib>
#include <cstring>
#endif

namespace pixlit {

const char* isa_name(Isa isa) noexcept {
    switch (isa) {
        case Isa::scalar: return "scalar";
        case Isa::sse2: return "sse2";
        case Isa::avx2: return "avx2";
        case Isa::neon: return "neon";
        case Isa::avx512: return "avx512";
    }
    return "unknown";
}

namespace {

#if PIXLIT_ENABLE_AVX2
// AVX2 needs the CPU flag and OS support for saving YMM state (OSXSAVE + XCR0 bits 1 and 2).
bool cpu_has_avx2() noexcept {
    unsigned a = 0, b = 0, c = 0, d = 0;
    if (!__get_cpuid(1, &a, &b, &c, &d)) return false;
    const bool osxsave = (c & (1u << 27)) != 0;
    const bool avx = (c & (1u << 28)) != 0;
    const bool popcnt = (c & (1u << 23)) != 0;
    if (!osxsave || !avx || !popcnt) return false;
    unsigned xcr0_lo = 0, xcr0_hi = 0;
    __asm__ volatile("xgetbv" : "=a"(xcr0_lo), "=d"(xcr0_hi) : "c"(0));
    (void)xcr0_hi;
    if ((xcr0_lo & 0x6u) != 0x6u) return false;
    if (__get_cpuid_max(0, nullptr) < 7) return false;
    __cpuid_count(7, 0, a, b, c, d);
    return (b & (1u << 5)) != 0;
}
#endif

#if PIXLIT_ENABLE_AVX512
// x86-64-v4's AVX-512 subset: AVX2's requirements, CPUID.(EAX=7,ECX=0):EBX bits 16 (F),
// 17 (DQ), 30 (BW), 31 (VL), and the OS saving opmask and ZMM state (XCR0 bits 5, 6, 7 on
// top of AVX's 1 and 2).
bool cpu_has_avx512() noexcept {
    if (!cpu_has_avx2()) return false;
    unsigned a = 0, b = 0, c = 0, d = 0;
    __cpuid_count(7, 0, a, b, c, d);
    const unsigned need = (1u << 16) | (1u << 17) | (1u << 30) | (1u << 31);
    if ((b & need) != need) return false;
    unsigned xcr0_lo = 0, xcr0_hi = 0;
    __asm__ volatile("xgetbv" : "=a"(xcr0_lo), "=d"(xcr0_hi) : "c"(0));
    (void)xcr0_hi;
    return (xcr0_lo & 0xE6u) == 0xE6u;
}
#endif

unsigned detect_mask() noexcept {
    unsigned mask = 1u << static_cast<unsigned>(Isa::scalar);
#if PIXLIT_ENABLE_SSE2
    mask |= 1u << static_cast<unsigned>(Isa::sse2);  // part of the x86-64 baseline
#endif
#if PIXLIT_ENABLE_AVX2
    if (cpu_has_avx2()) mask |= 1u << static_cast<unsigned>(Isa::avx2);
#endif
#if PIXLIT_ENABLE_AVX512
    if (cpu_has_avx512()) mask |= 1u << static_cast<unsigned>(Isa::avx512);
#endif
#if PIXLIT_ENABLE_NEON
    mask |= 1u << static_cast<unsigned>(Isa::neon);  // compiled only where the flags allow it
#endif
    return mask;
}

constexpr unsigned bit(Isa isa) noexcept { return 1u << static_cast<unsigned>(isa); }

// The ISAs PIXLIT_FORCE_ISA allows (all when it is unset or unrecognised).
struct Cap {
    unsigned allowed;
    bool forced;
};

Cap read_cap() noexcept {
    Cap cap{~0u, false};
#if !PIXLIT_BARE_METAL
    const char* v = std::getenv("PIXLIT_FORCE_ISA");
    if (v == nullptr) return cap;
    const unsigned s = bit(Isa::scalar);
    if (std::strcmp(v, "scalar") == 0) cap = {s, true};
    else if (std::strcmp(v, "sse2") == 0) cap = {s | bit(Isa::sse2), true};
    else if (std::strcmp(v, "avx2") == 0) cap = {s | bit(Isa::sse2) | bit(Isa::avx2), true};
    else if (std::strcmp(v, "avx512") == 0) cap = {s | bit(Isa::sse2) | bit(Isa::avx2) | bit(Isa::avx512), true};
    else if (std::strcmp(v, "neon") == 0) cap = {s | bit(Isa::neon), true};
#endif
    return cap;
}

struct State {
    unsigned mask;
    bool forced;
};

const State& state() noexcept {
    static const State s = [] {
        const Cap cap = read_cap();
        return State{detect_mask() & cap.allowed, cap.forced};
    }();
    return s;
}

}  // namespace

bool isa_supported(Isa isa) noexcept {
    return (state().mask >> static_cast<unsigned>(isa)) & 1u;
}

bool isa_forced() noexcept { return state().forced; }

Isa best_isa() noexcept {
    if (isa_supported(Isa::avx512)) return Isa::avx512;
    if (isa_supported(Isa::avx2)) return Isa::avx2;
    if (isa_supported(Isa::neon)) return Isa::neon;
    if (isa_supported(Isa::sse2)) return Isa::sse2;
    return Isa::scalar;
}

}  // namespace pixlit
