// pixlit paired lanes: a lane backend at twice the width of another, as two independent halves.
//
// For a base backend B (scalar, sse2, avx2, neon), namespace pixlit::simd::<B>x2 implements the
// whole lane API of simd_scalar.h with kLanes = 2 * B::kLanes. Every type is a pair {lo, hi}
// of B's type (lanes [0, B::kLanes) in lo), and every lane-wise operation is B's operation on
// lo and on hi: a kernel written against the API runs two blocks' dependency chains side by
// side, which a wide out-of-order core overlaps (a per-pixel block is latency-bound: about 400
// instructions on a 200-cycle chain at IPC ~1.1 on Zen 4). The operations whose lane order
// crosses the halves (pack_i16, widen_lo/hi, pack_u8, unpack_u8_lo/hi, swap_halves, movemask,
// mask_from_bits, mask_first_n, iota_*, partial loads and stores) follow the documented
// semantics at the doubled width, so every result is the bits that a native backend of that
// width would give (tests/platform: lanes: <B>x2 matches scalar). Bit masks have hi's bits
// shifted by B::kLanes, so kLanes <= 16 fits the API's unsigned masks.
//
//   namespace                 header             kLanes
//   pixlit::simd::scalarx2    simd_pair.h        8     any target (tests; bare metal)
//   pixlit::simd::sse2x2      simd_sse2x2.h      8     same TU rules as sse2
//   pixlit::simd::avx2x2      simd_avx2x2.h      16    same TU rules as avx2
//   pixlit::simd::neonx2      simd_neonx2.h      8     same TU rules as neon
//
// Each pair namespace also has `namespace base` (its B), kHalfLanes (B::kLanes) and kPaired
// (true), so that a kernel with ISA-specific helpers written on B's types applies them to
// .lo and .hi (lighting/src/perpixel/kernel_combiners.inl).
//
// ODR: the pair types live in the pair namespace (shared, like B's types); its functions in
// the inline namespace PIXLIT_SIMD_TU_NS, as every backend's (see simd.h).
#ifndef PIXLIT_PLATFORM_SIMD_PAIR_H
#define PIXLIT_PLATFORM_SIMD_PAIR_H

#include <cstdint>

#include "pixlit/platform/simd_scalar.h"

namespace pixlit::simd::scalarx2 {
namespace base = ::pixlit::simd::scalar;
#include "pixlit/platform/simd_pair_body.inl"
}  // namespace pixlit::simd::scalarx2

#endif
