// The seam between the per-ISA lane test translation units (compiled with that ISA's flags,
// containing nothing but lane code over raw arrays) and the checks in simd_test.cpp
// (baseline flags, doctest, the scalar reference). Keeping doctest and the standard library
// out of the -mavx2 TU means no inline function compiled for AVX2 can be shared with a
// baseline TU (see simd.h).
#ifndef PIXLIT_TESTS_PLATFORM_SIMD_TEST_API_H
#define PIXLIT_TESTS_PLATFORM_SIMD_TEST_API_H

#include <cstdint>

#include "pixlit/platform/cpu.h"

namespace pixlit::test::lanes {

// How the reference for an op is built from the 4-lane scalar backend:
//   chunk: lane-wise; chunk k of an N-lane vector is the scalar op on words [4k, 4k+4).
//   bcast: chunk k is the scalar op on the vector's first words (set1 reads a[0]).
//   special: the op crosses lanes or has a count; simd_test.cpp builds its reference.
enum class Shape : std::uint8_t { chunk, bcast, special };
// Float-input ops see no denormals on a flushing backend; float-result ops compare NaN as
// "any NaN" and, on a flushing backend, accept a zero of the right sign for a tiny result.
enum Flags : std::uint8_t { kNone = 0, kFloatIn = 1, kFloatOut = 2 };

#define PIXLIT_LANE_OPS(X)                                                   \
    X(load_store_f32, chunk, kNone)                                          \
    X(load_store_bytes, chunk, kNone)                                        \
    X(set1_f32, bcast, kNone)                                                \
    X(set1_i32, bcast, kNone)                                                \
    X(set1_i16, bcast, kNone)                                                \
    X(iota_i32, special, kNone)                                              \
    X(iota_f32, special, kFloatIn | kFloatOut)                               \
    X(mask_true, chunk, kNone)                                               \
    X(mask_false, chunk, kNone)                                              \
    X(mask_first_n, special, kNone)                                          \
    X(mask_from_bits, special, kNone)                                        \
    X(load_partial_f32, special, kNone)                                      \
    X(load_partial_i32, special, kNone)                                      \
    X(store_partial_f32, special, kNone)                                     \
    X(store_partial_i32, special, kNone)                                     \
    X(store_masked_f32, chunk, kNone)                                        \
    X(store_masked_i32, chunk, kNone)                                        \
    X(load_u8, special, kNone)                                               \
    X(load_u16, special, kNone)                                              \
    X(store_u8, special, kNone)                                              \
    X(store_u16, special, kNone)                                             \
    X(add_f32, chunk, kFloatIn | kFloatOut)                                  \
    X(sub_f32, chunk, kFloatIn | kFloatOut)                                  \
    X(mul_f32, chunk, kFloatIn | kFloatOut)                                  \
    X(div_f32, chunk, kFloatIn | kFloatOut)                                  \
    X(min_f32, chunk, kFloatIn)                                              \
    X(max_f32, chunk, kFloatIn)                                              \
    X(abs_f32, chunk, kNone)                                                 \
    X(neg_f32, chunk, kNone)                                                 \
    X(unary_minus_f32, chunk, kNone)                                         \
    X(sqrt_f32, chunk, kFloatIn | kFloatOut)                                 \
    X(floor_f32, chunk, kFloatIn | kFloatOut)                                \
    X(ceil_f32, chunk, kFloatIn | kFloatOut)                                 \
    X(eq_f32, chunk, kFloatIn)                                               \
    X(ne_f32, chunk, kFloatIn)                                               \
    X(lt_f32, chunk, kFloatIn)                                               \
    X(le_f32, chunk, kFloatIn)                                               \
    X(gt_f32, chunk, kFloatIn)                                               \
    X(ge_f32, chunk, kFloatIn)                                               \
    X(select_f32, chunk, kNone)                                              \
    X(to_f32, chunk, kNone)                                                  \
    X(trunc_i32, chunk, kFloatIn)                                            \
    X(round_i32, chunk, kFloatIn)                                            \
    X(bitcast_roundtrip, chunk, kNone)                                       \
    X(as_i16_add, chunk, kNone)                                              \
    X(add_i32, chunk, kNone)                                                 \
    X(sub_i32, chunk, kNone)                                                 \
    X(neg_i32, chunk, kNone)                                                 \
    X(mullo_i32, chunk, kNone)                                               \
    X(min_i32, chunk, kNone)                                                 \
    X(max_i32, chunk, kNone)                                                 \
    X(abs_i32, chunk, kNone)                                                 \
    X(and_i32, chunk, kNone)                                                 \
    X(or_i32, chunk, kNone)                                                  \
    X(xor_i32, chunk, kNone)                                                 \
    X(not_i32, chunk, kNone)                                                 \
    X(andnot_i32, chunk, kNone)                                              \
    X(sll0_i32, chunk, kNone)                                                \
    X(sll1_i32, chunk, kNone)                                                \
    X(sll13_i32, chunk, kNone)                                               \
    X(sll31_i32, chunk, kNone)                                               \
    X(srl0_i32, chunk, kNone)                                                \
    X(srl1_i32, chunk, kNone)                                                \
    X(srl13_i32, chunk, kNone)                                               \
    X(srl31_i32, chunk, kNone)                                               \
    X(sra0_i32, chunk, kNone)                                                \
    X(sra1_i32, chunk, kNone)                                                \
    X(sra13_i32, chunk, kNone)                                               \
    X(sra31_i32, chunk, kNone)                                               \
    X(eq_i32, chunk, kNone)                                                  \
    X(ne_i32, chunk, kNone)                                                  \
    X(lt_i32, chunk, kNone)                                                  \
    X(le_i32, chunk, kNone)                                                  \
    X(gt_i32, chunk, kNone)                                                  \
    X(ge_i32, chunk, kNone)                                                  \
    X(select_i32, chunk, kNone)                                              \
    X(mask_and, chunk, kNone)                                                \
    X(mask_or, chunk, kNone)                                                 \
    X(mask_xor, chunk, kNone)                                                \
    X(mask_not, chunk, kNone)                                                \
    X(mask_andnot, chunk, kNone)                                             \
    X(movemask, special, kNone)                                              \
    X(any, special, kNone)                                                   \
    X(all, special, kNone)                                                   \
    X(none, special, kNone)                                                  \
    X(add_i16, chunk, kNone)                                                 \
    X(sub_i16, chunk, kNone)                                                 \
    X(adds_i16, chunk, kNone)                                                \
    X(subs_i16, chunk, kNone)                                                \
    X(min_i16, chunk, kNone)                                                 \
    X(max_i16, chunk, kNone)                                                 \
    X(mullo_i16, chunk, kNone)                                               \
    X(mulhi_i16, chunk, kNone)                                               \
    X(mulhrs_i16, chunk, kNone)                                              \
    X(abs_i16, chunk, kNone)                                                 \
    X(swap_halves, special, kNone)                                           \
    X(and_i16, chunk, kNone)                                                 \
    X(or_i16, chunk, kNone)                                                  \
    X(xor_i16, chunk, kNone)                                                 \
    X(not_i16, chunk, kNone)                                                 \
    X(andnot_i16, chunk, kNone)                                              \
    X(sll0_i16, chunk, kNone)                                                \
    X(sll1_i16, chunk, kNone)                                                \
    X(sll7_i16, chunk, kNone)                                                \
    X(sll15_i16, chunk, kNone)                                               \
    X(srl0_i16, chunk, kNone)                                                \
    X(srl1_i16, chunk, kNone)                                                \
    X(srl7_i16, chunk, kNone)                                                \
    X(srl15_i16, chunk, kNone)                                               \
    X(sra0_i16, chunk, kNone)                                                \
    X(sra1_i16, chunk, kNone)                                                \
    X(sra7_i16, chunk, kNone)                                                \
    X(sra15_i16, chunk, kNone)                                               \
    X(pack_i16, special, kNone)                                              \
    X(widen_lo, special, kNone)                                              \
    X(widen_hi, special, kNone)                                              \
    X(pack_u8, special, kNone)                                               \
    X(unpack_u8_lo, special, kNone)                                          \
    X(unpack_u8_hi, special, kNone)                                          \
    X(gather_i32, chunk, kNone)                                              \
    X(gather_f32, chunk, kNone)                                              \
    X(gather_i32_masked, chunk, kNone)                                       \
    X(gather_f32_masked, chunk, kNone)                                       \
    X(gather_u8x4, chunk, kNone)

enum class Op : int {
#define PIXLIT_X(name, shape, flags) name,
    PIXLIT_LANE_OPS(PIXLIT_X)
#undef PIXLIT_X
    count
};
inline constexpr int kOpCount = static_cast<int>(Op::count);

// Gathers index a table of kGatherTableSize words with (c & (kGatherTableSize - 1));
// gather_u8x4 reads its bytes at byte offset min(c & 255, 252).
inline constexpr int kGatherTableSize = 64;
// Words of out that a store-type op does not write keep this value.
inline constexpr std::uint32_t kSentinel = 0xA5A5A5A5u;

// Runs op on `vectors` consecutive vectors: inputs a, b, c and output out each hold
// vectors * lanes 32-bit words (I16 ops see the same bytes as 2 * lanes int16).
using RunOps = void (*)(Op op, const std::uint32_t* a, const std::uint32_t* b,
                        const std::uint32_t* c, const std::int32_t* table, std::uint32_t* out,
                        int vectors);

struct LaneBackend {
    const char* name;
    Isa isa;
    int lanes;
    bool flushes_denormals;
    RunOps run;
};

// Defined by each per-ISA test TU that the build compiles.
LaneBackend scalar_backend() noexcept;
LaneBackend sse2_backend() noexcept;
LaneBackend avx2_backend() noexcept;
LaneBackend avx512_backend() noexcept;
LaneBackend neon_backend() noexcept;
// The paired backends (simd_pair.h): twice the base's lanes, as two halves.
LaneBackend scalarx2_backend() noexcept;
LaneBackend sse2x2_backend() noexcept;
LaneBackend avx2x2_backend() noexcept;
LaneBackend neonx2_backend() noexcept;

}  // namespace pixlit::test::lanes

#endif
