// pixlit-bench-platform: throughput of lane operations per backend (one body, one TU per ISA).
#ifndef PIXLIT_BENCH_PLATFORM_LANE_BENCH_H
#define PIXLIT_BENCH_PLATFORM_LANE_BENCH_H

#include <cstdint>

namespace pixlit::bench::lanes {

// Element counts are multiples of 64 (the widest block of every kernel below).
struct Arrays {
    const float* x;
    const float* y;
    float* out_f;
    const std::int16_t* p;
    const std::int16_t* q;
    std::int16_t* out_h;
    const std::int32_t* index;  // each in [0, 256)
    const std::int32_t* table;  // 256 entries
    std::int32_t* out_i;
    int count;  // floats / int32s; the int16 arrays hold 2 * count
};

using Kernel = void (*)(const Arrays&);

struct KernelSet {
    const char* isa;
    int lanes;
    Kernel float_math;   // out = sqrt(x*x + y*y) / (|x| + 1), floor, min/max
    Kernel q15_math;     // out = adds(mulhrs(p, q), p) >> 1 (int16)
    Kernel gather;       // out = table[index] + mullo(index, 3)
    Kernel pack_rgba;    // float [0,1] -> round_i32 -> pack_i16 -> pack_u8
};

KernelSet scalar_kernels() noexcept;
KernelSet sse2_kernels() noexcept;
KernelSet avx2_kernels() noexcept;
KernelSet neon_kernels() noexcept;

}  // namespace pixlit::bench::lanes

#endif
