// Every lane operation of every SIMD backend that this build compiles and this CPU runs,
// against the scalar backend, bit for bit (NaN results: any NaN), on seeded random vectors
// biased towards the extremes (+-0, +-Inf, NaN, denormals, INT_MIN, 2^23, 2^31, int16 limits).
// The scalar backend itself is checked against double / 64-bit integer arithmetic.
#include <doctest/doctest.h>

#include <cfloat>
#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "pixlit/platform/cpu.h"
#include "pixlit/platform/simd_scalar.h"
#include "rng.h"
#include "simd_test_api.h"
#include "test_scale.h"

namespace {

using namespace pixlit::test::lanes;
namespace sc = pixlit::simd::scalar;
using pixlit::Isa;
using pixlit::test::Rng;

// Vectors per op and backend: 100k on hosted builds, 1500 on bare metal. Hosted runs under a
// slow emulator (qemu-arm: about 3 minutes at 100k) may lower it with PIXLIT_LANE_VECTORS.
int vectors_per_op_default() {
    int n = static_cast<int>(pixlit::test::scaled_count(100000, 1500));
#if !PIXLIT_BARE_METAL
    if (const char* env = std::getenv("PIXLIT_LANE_VECTORS")) {
        const long v = std::strtol(env, nullptr, 10);
        if (v >= 1000 && v <= 10000000) n = static_cast<int>(v);
    }
#endif
    return n;
}
const int kVectorsPerOp = vectors_per_op_default();
// A pair backend (simd_pair.h) runs its base backend's operations, which the base's own test
// checks at kVectorsPerOp, on each half: what is new is the half order and the cross-half
// operations, and a wrong one (pack_i16 halves swapped, a wrong mask_from_bits) failed 58-99 %
// of vectors when injected. A fifth of the vectors (at least 1000) finds those.
const int kPairVectorsPerOp = kVectorsPerOp / 5 > 1000 ? kVectorsPerOp / 5 : 1000;
// With PIXLIT_FORCE_ISA set (ctest's platform_force_* entries), the non-vacuity test re-runs
// backends whose own test cases were filtered out and which the uncapped `platform` entry of
// the same binary checks in full: there it only has to show that they run and pass.
constexpr int kForcedVectorsPerOp = 1000;

struct OpInfo {
    const char* name;
    Shape shape;
    int flags;
};
const OpInfo& op_info(Op op) {
    static const OpInfo table[] = {
#define PIXLIT_X(name, shape, flags) {#name, Shape::shape, flags},
        PIXLIT_LANE_OPS(PIXLIT_X)
#undef PIXLIT_X
    };
    return table[static_cast<int>(op)];
}

std::uint32_t f2w(float f) {
    std::uint32_t w;
    std::memcpy(&w, &f, sizeof w);
    return w;
}
float w2f(std::uint32_t w) {
    float f;
    std::memcpy(&f, &w, sizeof f);
    return f;
}
std::int32_t w2i(std::uint32_t w) {
    std::int32_t i;
    std::memcpy(&i, &w, sizeof i);
    return i;
}
std::uint32_t i2w(std::int32_t i) {
    std::uint32_t w;
    std::memcpy(&w, &i, sizeof w);
    return w;
}
bool is_nan_word(std::uint32_t w) { return (w & 0x7F800000u) == 0x7F800000u && (w & 0x7FFFFFu) != 0; }
bool is_denormal_word(std::uint32_t w) { return (w & 0x7F800000u) == 0 && (w & 0x7FFFFFu) != 0; }

const std::uint32_t kSpecialFloats[] = {
    0x00000000u, 0x80000000u, 0x7F800000u, 0xFF800000u, 0x7FC00000u, 0xFFC00000u, 0x7F800001u,
    0x7FA00000u, 0xFFFFFFFFu, 0x00000001u, 0x80000001u, 0x007FFFFFu, 0x807FFFFFu, 0x00800000u,
    0x80800000u, 0x7F7FFFFFu, 0xFF7FFFFFu, f2w(1.0f), f2w(-1.0f), f2w(0.5f), f2w(-0.5f),
    f2w(1.5f), f2w(-1.5f), f2w(2.5f), f2w(-2.5f), f2w(3.5f), f2w(-3.5f), f2w(0.49999997f),
    f2w(8388607.5f), f2w(-8388607.5f), f2w(8388608.0f), f2w(-8388608.0f), f2w(8388609.0f),
    f2w(16777217.0f), f2w(2147483520.0f), f2w(2147483648.0f), f2w(-2147483648.0f),
    f2w(-2147483904.0f), f2w(4294967296.0f), f2w(1e-30f), f2w(-1e-30f), f2w(1e30f), f2w(3.0f),
    f2w(1e-20f), f2w(0.1f), f2w(-7.75f), f2w(255.5f), f2w(65535.0f),
};
const std::int32_t kSpecialInts[] = {
    0, 1, -1, 2, INT32_MIN, INT32_MAX, INT32_MIN + 1, INT32_MAX - 1, 0x7FFF, 0x8000, -0x8000,
    -0x8001, 0xFFFF, 0x10000, 0x00FF00FF, 255, 256, -256, 16777217, -16777217,
    static_cast<std::int32_t>(0x80008000u), 0x7FFF7FFF, 0x7FFF8000, static_cast<std::int32_t>(0x80007FFFu),
    0x40004000, static_cast<std::int32_t>(0xC000C000u), 0x01000100, 0x00FF0100,
};
const std::int16_t kSpecialI16[] = {0, 1, -1, 2, 32767, -32768, -32767, 255, 256, -256, 0x4000,
                                    -0x4000, 0x3FFF, 181, -182, 127, 128, -129};

std::uint32_t random_word(Rng& rng) {
    switch (rng.uniform_int(0, 6)) {
        case 0: return rng.next_u32();
        case 1: return kSpecialFloats[rng.uniform_int(0, std::size(kSpecialFloats) - 1)];
        case 2: return i2w(kSpecialInts[rng.uniform_int(0, std::size(kSpecialInts) - 1)]);
        case 3: {  // moderate floats, many of them halves or near-integers
            const float x = rng.uniformf(-1000.0f, 1000.0f);
            return f2w(rng.coin() ? std::floor(x) + 0.5f : x);
        }
        case 4: return i2w(rng.uniform_i32(-300, 300));
        case 5: {
            const auto lo = static_cast<std::uint16_t>(kSpecialI16[rng.uniform_int(0, std::size(kSpecialI16) - 1)]);
            const auto hi = static_cast<std::uint16_t>(kSpecialI16[rng.uniform_int(0, std::size(kSpecialI16) - 1)]);
            return static_cast<std::uint32_t>(lo) | (static_cast<std::uint32_t>(hi) << 16);
        }
        default: {  // random int16 pairs of moderate size
            const auto lo = static_cast<std::uint16_t>(rng.uniform_i32(-600, 600));
            const auto hi = static_cast<std::uint16_t>(rng.uniform_i32(-600, 600));
            return static_cast<std::uint32_t>(lo) | (static_cast<std::uint32_t>(hi) << 16);
        }
    }
}

// ---- the reference: an N-lane op built from 4-lane scalar operations ----
constexpr int kS = sc::kLanes;
const LaneBackend& scalar_ref() {
    static const LaneBackend b = scalar_backend();
    return b;
}

void reference_one(Op op, int n_lanes, const std::uint32_t* a, const std::uint32_t* b,
                   const std::uint32_t* c, const std::int32_t* table, std::uint32_t* out) {
    const OpInfo& info = op_info(op);
    const int chunks = n_lanes / kS;
    if (info.shape == Shape::chunk) {
        for (int k = 0; k < chunks; ++k) scalar_ref().run(op, a + kS * k, b + kS * k, c + kS * k, table, out + kS * k, 1);
        return;
    }
    if (info.shape == Shape::bcast) {
        for (int k = 0; k < chunks; ++k) scalar_ref().run(op, a, b, c, table, out + kS * k, 1);
        return;
    }
    const int count = static_cast<int>(c[0] % static_cast<std::uint32_t>(n_lanes + 3)) - 1;
    auto i16_at = [](const std::uint32_t* w, int i) {
        std::int16_t h;
        std::memcpy(&h, reinterpret_cast<const unsigned char*>(w) + 2 * i, sizeof h);
        return h;
    };
    auto bytes = [](const std::uint32_t* w) { return reinterpret_cast<const std::uint8_t*>(w); };
    unsigned char* ob = reinterpret_cast<unsigned char*>(out);
    for (int k = 0; k < chunks; ++k) {
        std::uint32_t* o = out + kS * k;
        switch (op) {
            case Op::iota_i32:
                sc::store_bytes(o, sc::iota_i32(w2i(a[0] + static_cast<std::uint32_t>(kS * k))));
                break;
            case Op::iota_f32:
                sc::store_bytes(o, sc::as_i32(sc::set1_f32(w2f(a[0])) + sc::to_f32(sc::iota_i32(kS * k))));
                break;
            case Op::mask_first_n: sc::store_bytes(o, sc::as_i32(sc::mask_first_n(count - kS * k))); break;
            case Op::mask_from_bits:
                sc::store_bytes(o, sc::as_i32(sc::mask_from_bits((a[0] & ((1u << n_lanes) - 1u)) >> (kS * k))));
                break;
            case Op::load_partial_f32:
            case Op::load_partial_i32:
                sc::store_bytes(o, sc::load_partial_i32(reinterpret_cast<const std::int32_t*>(a) + kS * k, count - kS * k));
                break;
            case Op::store_partial_f32:
            case Op::store_partial_i32: {
                std::int32_t y[kS];
                for (std::int32_t& e : y) e = w2i(kSentinel);
                sc::store_partial(y, sc::load_bytes(a + kS * k), count - kS * k);
                std::memcpy(o, y, sizeof y);
                break;
            }
            case Op::load_u8: sc::store_bytes(o, sc::load_u8(bytes(a) + kS * k)); break;
            case Op::load_u16: {
                std::uint16_t x[kS];
                std::memcpy(x, bytes(a) + 2 * kS * k, sizeof x);
                sc::store_bytes(o, sc::load_u16(x));
                break;
            }
            case Op::store_u8: {
                if (k == 0) for (int i = 0; i < n_lanes; ++i) out[i] = kSentinel;
                sc::store_u8(ob + kS * k, sc::load_bytes(a + kS * k));
                break;
            }
            case Op::store_u16: {
                if (k == 0) for (int i = 0; i < n_lanes; ++i) out[i] = kSentinel;
                std::uint16_t y[kS];
                sc::store_u16(y, sc::load_bytes(a + kS * k));
                std::memcpy(ob + 2 * kS * k, y, sizeof y);
                break;
            }
            case Op::movemask:
            case Op::any:
            case Op::all:
            case Op::none: {
                if (k == 0) for (int i = 0; i < n_lanes; ++i) out[i] = 0;
                const sc::I32 x = sc::load_bytes(a + kS * k);
                const sc::I32 seven = sc::set1_i32(7), zero = sc::set1_i32(0);
                if (op == Op::movemask) out[0] |= sc::movemask(x < zero) << (kS * k);
                // Combine per-chunk answers: any = OR, all and none = AND.
                if (op == Op::any) out[0] |= sc::any((x & seven) == zero) ? 1u : 0u;
                if (op == Op::all) out[0] = (k == 0 || out[0]) && sc::all((x & seven) != zero) ? 1u : 0u;
                if (op == Op::none) out[0] = (k == 0 || out[0]) && sc::none((x & seven) == zero) ? 1u : 0u;
                break;
            }
            case Op::pack_i16: {
                std::int16_t r[2 * kS];
                sc::store(r, sc::pack_i16(sc::load_bytes(a + kS * k), sc::load_bytes(b + kS * k)));
                std::memcpy(ob + 2 * kS * k, r, kS * sizeof(std::int16_t));
                std::memcpy(ob + 2 * (n_lanes + kS * k), r + kS, kS * sizeof(std::int16_t));
                break;
            }
            case Op::widen_lo:
            case Op::widen_hi: {
                const int first = (op == Op::widen_lo ? 0 : n_lanes) + kS * k;
                std::int16_t h[2 * kS] = {};
                for (int i = 0; i < kS; ++i) h[kS + i] = i16_at(a, first + i);
                sc::store_bytes(o, sc::widen_hi(sc::load_i16(h)));
                break;
            }
            case Op::pack_u8: {
                std::int16_t x[2 * kS], y[2 * kS];
                for (int i = 0; i < 2 * kS; ++i) {
                    x[i] = i16_at(a, 2 * kS * k + i);
                    y[i] = i16_at(b, 2 * kS * k + i);
                }
                std::uint8_t r[4 * kS];
                sc::store_bytes(r, sc::pack_u8(sc::load_i16(x), sc::load_i16(y)));
                std::memcpy(ob + 2 * kS * k, r, 2 * kS);
                std::memcpy(ob + 2 * n_lanes + 2 * kS * k, r + 2 * kS, 2 * kS);
                break;
            }
            case Op::unpack_u8_lo:
            case Op::unpack_u8_hi: {
                const int first = (op == Op::unpack_u8_lo ? 0 : 2 * n_lanes) + 2 * kS * k;
                std::uint8_t x[4 * kS] = {};
                std::memcpy(x, bytes(a) + first, 2 * kS);
                std::int16_t r[2 * kS];
                sc::store(r, sc::unpack_u8_lo(sc::load_bytes(x)));
                std::memcpy(ob + 4 * kS * k, r, sizeof r);
                break;
            }
            case Op::swap_halves: {
                // I16 lane i of the result is lane (i + n) mod 2n of the input.
                for (int i = 0; i < 2 * kS; ++i) {
                    const int dst = 2 * kS * k + i;
                    const std::int16_t h = i16_at(a, (dst + n_lanes) % (2 * n_lanes));
                    std::memcpy(ob + 2 * dst, &h, sizeof h);
                }
                break;
            }
            default: FAIL("no reference for special op ", op_info(op).name); return;
        }
    }
}

bool words_match(const OpInfo& info, bool flushes, std::uint32_t expected, std::uint32_t actual) {
    if (expected == actual) return true;
    if (!(info.flags & kFloatOut)) return false;
    if (is_nan_word(expected) && is_nan_word(actual)) return true;
    // Flush to zero: a result at or below FLT_MIN in magnitude may become a zero of its sign.
    if (flushes && (actual & 0x7FFFFFFFu) == 0 && (actual & 0x80000000u) == (expected & 0x80000000u) &&
        std::fabs(w2f(expected)) <= FLT_MIN)
        return true;
    return false;
}

// Runs every op on one backend; returns the number of mismatching vectors.
long check_backend(const LaneBackend& be, int vectors_per_op = kVectorsPerOp) {
    const int n = be.lanes;
    REQUIRE(n % kS == 0);
    std::int32_t table[kGatherTableSize];
    Rng table_rng(0x7AB1Eu);
    for (std::int32_t& t : table) t = w2i(random_word(table_rng));
    const int batch = vectors_per_op < 1000 ? vectors_per_op : 1000;
    const std::size_t words = static_cast<std::size_t>(batch) * static_cast<std::size_t>(n);
    std::vector<std::uint32_t> a(words), b(words), c(words), out(words), ref(words);
    long total_bad = 0;
    for (int op_i = 0; op_i < kOpCount; ++op_i) {
        const Op op = static_cast<Op>(op_i);
        const OpInfo& info = op_info(op);
        Rng rng(0x51D0u + static_cast<std::uint64_t>(op_i));
        long bad = 0;
        int reported = 0;
        for (int done = 0; done < vectors_per_op; done += batch) {
            for (std::size_t i = 0; i < words; ++i) {
                a[i] = random_word(rng);
                b[i] = random_word(rng);
                c[i] = random_word(rng);
                if (be.flushes_denormals && (info.flags & kFloatIn)) {
                    if (is_denormal_word(a[i])) a[i] &= 0x80000000u;
                    if (is_denormal_word(b[i])) b[i] &= 0x80000000u;
                }
            }
            be.run(op, a.data(), b.data(), c.data(), table, out.data(), batch);
            for (int v = 0; v < batch; ++v) {
                const std::size_t off = static_cast<std::size_t>(v) * static_cast<std::size_t>(n);
                reference_one(op, n, &a[off], &b[off], &c[off], table, &ref[off]);
                bool ok = true;
                for (int i = 0; i < n; ++i)
                    ok = ok && words_match(info, be.flushes_denormals, ref[off + static_cast<std::size_t>(i)], out[off + static_cast<std::size_t>(i)]);
                if (ok) continue;
                ++bad;
                if (reported++ < 3) {
                    char line[512];
                    int len = std::snprintf(line, sizeof line, "%s %s: a/b/c/expected/actual:", be.name, info.name);
                    for (const std::vector<std::uint32_t>* w : {&a, &b, &c, &ref, &out}) {
                        len += std::snprintf(line + len, sizeof line - static_cast<std::size_t>(len), " |");
                        for (int i = 0; i < n && len < 480; ++i)
                            len += std::snprintf(line + len, sizeof line - static_cast<std::size_t>(len), " %08" PRIx32, (*w)[off + static_cast<std::size_t>(i)]);
                    }
                    MESSAGE(doctest::String(line));
                }
            }
        }
        CHECK_MESSAGE(bad == 0, doctest::String(be.name), " ", doctest::String(info.name), ": ", bad, " of ", vectors_per_op, " vectors differ from scalar");
        total_bad += bad;
    }
    return total_bad;
}

// Which backends check_backend() ran, for the non-vacuity test (bit = Isa), single and paired.
unsigned g_ran_mask = 0;
unsigned g_ran_pair_mask = 0;

// vectors 0: the full count for the backend (kPairVectorsPerOp for a pair, else kVectorsPerOp).
void run_backend_test(const LaneBackend& be, Isa isa, int base_lanes = 0, int vectors = 0) {
    if (!pixlit::isa_supported(isa)) {
        MESSAGE(doctest::String(be.name), ": compiled but not run (isa_supported() is false: CPU lacks it or PIXLIT_FORCE_ISA caps it)");
        return;
    }
    CHECK(be.isa == isa);
    // A pair backend has exactly twice its base's lanes (simd_pair.h).
    if (base_lanes > 0) CHECK(be.lanes == 2 * base_lanes);
    if (vectors == 0) vectors = base_lanes > 0 ? kPairVectorsPerOp : kVectorsPerOp;
    const long bad = check_backend(be, vectors);
    (base_lanes > 0 ? g_ran_pair_mask : g_ran_mask) |= 1u << static_cast<unsigned>(isa);
    MESSAGE(doctest::String(be.name), " lane test ran: ", be.lanes, " lanes, ", kOpCount, " ops x ", vectors,
            " vectors, ", bad, " mismatches", doctest::String(be.flushes_denormals ? " (flushes denormals)" : ""));
}

}  // namespace

TEST_CASE("lanes: the reference builder reproduces the scalar backend at 4 lanes") {
    // Special-shape references are rebuilt from scalar pieces; at kLanes == 4 they must equal
    // the scalar backend run directly, which validates the rearrangements used for AVX2.
    CHECK(check_backend(scalar_ref(), kVectorsPerOp / 10) == 0);
}

#if PIXLIT_ENABLE_SSE2
TEST_CASE("lanes: sse2 matches scalar") { run_backend_test(sse2_backend(), Isa::sse2); }
#endif
#if PIXLIT_ENABLE_AVX2
TEST_CASE("lanes: avx2 matches scalar") { run_backend_test(avx2_backend(), Isa::avx2); }
#endif
#if PIXLIT_ENABLE_AVX512
TEST_CASE("lanes: avx512 matches scalar") { run_backend_test(avx512_backend(), Isa::avx512); }
#endif
#if PIXLIT_ENABLE_NEON
TEST_CASE("lanes: neon matches scalar") { run_backend_test(neon_backend(), Isa::neon); }
#endif

// The paired backends (simd_pair.h) against the scalar semantics at the doubled width: the
// same op list and the same references, so pack/widen/unpack lane orders, partial and masked
// memory, masks, iota and gathers are checked across the two halves.
TEST_CASE("lanes: scalarx2 matches scalar") { run_backend_test(scalarx2_backend(), Isa::scalar, scalar_backend().lanes); }
#if PIXLIT_ENABLE_SSE2
TEST_CASE("lanes: sse2x2 matches scalar") { run_backend_test(sse2x2_backend(), Isa::sse2, sse2_backend().lanes); }
#endif
#if PIXLIT_ENABLE_AVX2
TEST_CASE("lanes: avx2x2 matches scalar") { run_backend_test(avx2x2_backend(), Isa::avx2, avx2_backend().lanes); }
#endif
#if PIXLIT_ENABLE_NEON
TEST_CASE("lanes: neonx2 matches scalar") { run_backend_test(neonx2_backend(), Isa::neon, neon_backend().lanes); }
#endif

TEST_CASE("lanes: every SIMD backend this CPU supports is tested") {
    // Runs any supported backend, and its pair (simd_pair.h), whose own test case was filtered
    // out, so that this test alone proves the lane layer is not passing vacuously. Scalar is
    // the reference: only its pair is checked, on every target.
    const struct {
        Isa isa;
        LaneBackend (*single)() noexcept;
        LaneBackend (*pair)() noexcept;   // null: no pair (avx512: its kernels do not pair)
    } compiled[] = {
        {Isa::scalar, &scalar_backend, &scalarx2_backend},
#if PIXLIT_ENABLE_SSE2
        {Isa::sse2, &sse2_backend, &sse2x2_backend},
#endif
#if PIXLIT_ENABLE_AVX2
        {Isa::avx2, &avx2_backend, &avx2x2_backend},
#endif
#if PIXLIT_ENABLE_AVX512
        {Isa::avx512, &avx512_backend, nullptr},
#endif
#if PIXLIT_ENABLE_NEON
        {Isa::neon, &neon_backend, &neonx2_backend},
#endif
    };
    const int vectors = pixlit::isa_forced() ? kForcedVectorsPerOp : 0;
    unsigned expected = 0, expected_pairs = 0;
    for (const auto& entry : compiled) {
        if (!pixlit::isa_supported(entry.isa)) continue;
        const unsigned bit = 1u << static_cast<unsigned>(entry.isa);
        if (entry.isa != Isa::scalar) {
            expected |= bit;
            if (!(g_ran_mask & bit)) run_backend_test(entry.single(), entry.isa, 0, vectors);
        }
        if (entry.pair == nullptr) continue;
        expected_pairs |= bit;
        if (!(g_ran_pair_mask & bit)) run_backend_test(entry.pair(), entry.isa, entry.single().lanes, vectors);
    }
    CHECK(g_ran_mask == expected);
    CHECK(g_ran_pair_mask == expected_pairs);
    CHECK(((g_ran_pair_mask >> static_cast<unsigned>(Isa::scalar)) & 1u) == 1u);
    doctest::String ran;
    for (int i = 1; i < pixlit::kIsaCount; ++i)
        if ((g_ran_mask >> i) & 1u) ran += doctest::String(pixlit::isa_name(static_cast<Isa>(i))) + " ";
    MESSAGE("SIMD backends tested against scalar: ", ran.size() ? ran : doctest::String("(none)"));
#if defined(__x86_64__) && PIXLIT_ENABLE_SSE2
    // SSE2 is part of x86-64: only an explicit PIXLIT_FORCE_ISA=scalar may skip it.
    if (pixlit::isa_forced() && !pixlit::isa_supported(Isa::sse2))
        MESSAGE("sse2 not run: PIXLIT_FORCE_ISA caps it");
    else
        CHECK(((g_ran_mask >> static_cast<unsigned>(Isa::sse2)) & 1u) == 1u);
#endif
#if PIXLIT_ENABLE_NEON
    if (!pixlit::isa_forced()) CHECK(((g_ran_mask >> static_cast<unsigned>(Isa::neon)) & 1u) == 1u);
#endif
}

// ---- the scalar backend against double and 64-bit integer arithmetic ----

namespace {
double d(float f) { return static_cast<double>(f); }
std::int32_t sat(std::int64_t x, std::int64_t lo, std::int64_t hi) {
    return static_cast<std::int32_t>(x < lo ? lo : (x > hi ? hi : x));
}
std::int32_t ref_cvt(double x) {  // SSE rule: in range or INT_MIN
    return (x >= -2147483648.0 && x < 2147483648.0) ? static_cast<std::int32_t>(x) : INT32_MIN;
}
bool same_float(float e, float a) {
    if (std::isnan(e)) return std::isnan(a);
    return f2w(e) == f2w(a);
}
}  // namespace

TEST_CASE("lanes: scalar float ops equal correctly rounded double results") {
    Rng rng(0xF10A7u);
    const int n = static_cast<int>(pixlit::test::scaled_count(200000, 5000));
    long bad = 0;
    for (int it = 0; it < n; ++it) {
        float x[kS], y[kS];
        for (int i = 0; i < kS; ++i) {
            x[i] = w2f(random_word(rng));
            y[i] = w2f(random_word(rng));
        }
        const sc::F32 vx = sc::load_f32(x), vy = sc::load_f32(y);
        float r[9][kS];
        std::int32_t ri[2][kS];
        sc::store(r[0], vx + vy);
        sc::store(r[1], vx - vy);
        sc::store(r[2], vx * vy);
        sc::store(r[3], vx / vy);
        sc::store(r[4], sc::sqrt(vx));
        sc::store(r[5], sc::floor(vx));
        sc::store(r[6], sc::ceil(vx));
        sc::store(r[7], sc::min(vx, vy));
        sc::store(r[8], sc::max(vx, vy));
        sc::store(ri[0], sc::trunc_i32(vx));
        sc::store(ri[1], sc::round_i32(vx));
        for (int i = 0; i < kS; ++i) {
            // double has more than 2*24+2 bits, so rounding the double result once is exact.
            bool ok = same_float(static_cast<float>(d(x[i]) + d(y[i])), r[0][i]) &&
                      same_float(static_cast<float>(d(x[i]) - d(y[i])), r[1][i]) &&
                      same_float(static_cast<float>(d(x[i]) * d(y[i])), r[2][i]) &&
                      same_float(static_cast<float>(d(x[i]) / d(y[i])), r[3][i]) &&
                      same_float(static_cast<float>(std::sqrt(d(x[i]))), r[4][i]) &&
                      same_float(static_cast<float>(std::floor(d(x[i]))), r[5][i]) &&
                      same_float(static_cast<float>(std::ceil(d(x[i]))), r[6][i]) &&
                      f2w(r[7][i]) == f2w(x[i] < y[i] ? x[i] : y[i]) &&
                      f2w(r[8][i]) == f2w(x[i] > y[i] ? x[i] : y[i]) &&
                      ri[0][i] == ref_cvt(std::trunc(d(x[i]))) &&
                      ri[1][i] == ref_cvt(std::nearbyint(d(x[i])));
            if (!ok && bad++ < 3) MESSAGE("x=", x[i], " y=", y[i], " (lane ", i, ")");
        }
    }
    CHECK(bad == 0);
}

TEST_CASE("lanes: scalar integer ops equal 64-bit integer arithmetic") {
    Rng rng(0x1A7u);
    const int n = static_cast<int>(pixlit::test::scaled_count(200000, 5000));
    long bad = 0;
    for (int it = 0; it < n; ++it) {
        std::int32_t x[kS], y[kS];
        std::int16_t p[2 * kS], q[2 * kS];
        for (int i = 0; i < kS; ++i) {
            x[i] = w2i(random_word(rng));
            y[i] = w2i(random_word(rng));
        }
        std::memcpy(p, x, sizeof p);
        std::memcpy(q, y, sizeof q);
        const sc::I32 vx = sc::load_i32(x), vy = sc::load_i32(y);
        const sc::I16 vp = sc::load_i16(p), vq = sc::load_i16(q);
        std::int32_t r[6][kS];
        sc::store(r[0], sc::mullo(vx, vy));
        sc::store(r[1], sc::abs(vx));
        sc::store(r[2], sc::sra<7>(vx));
        sc::store(r[3], sc::srl<7>(vx));
        sc::store(r[4], sc::as_i32(sc::to_f32(vx)));
        sc::store(r[5], sc::sll<9>(vx));
        std::int16_t h[6][2 * kS];
        sc::store(h[0], sc::adds(vp, vq));
        sc::store(h[1], sc::subs(vp, vq));
        sc::store(h[2], sc::mulhi(vp, vq));
        sc::store(h[3], sc::mulhrs(vp, vq));
        sc::store(h[4], sc::mullo(vp, vq));
        sc::store(h[5], sc::pack_i16(vx, vy));
        for (int i = 0; i < kS; ++i) {
            const std::int64_t xi = x[i], yi = y[i];
            const std::uint64_t prod = static_cast<std::uint64_t>(xi * yi) & 0xFFFFFFFFu;
            bool ok = static_cast<std::uint32_t>(r[0][i]) == prod &&
                      r[1][i] == (xi == INT32_MIN ? INT32_MIN : static_cast<std::int32_t>(xi < 0 ? -xi : xi)) &&
                      r[2][i] == static_cast<std::int32_t>(std::floor(static_cast<double>(xi) / 128.0)) &&
                      static_cast<std::uint32_t>(r[3][i]) == static_cast<std::uint32_t>(x[i]) / 128u &&
                      f2w(static_cast<float>(xi)) == static_cast<std::uint32_t>(r[4][i]) &&
                      static_cast<std::uint32_t>(r[5][i]) == ((static_cast<std::uint32_t>(x[i]) << 9) & 0xFFFFFFFFu) &&
                      h[5][i] == sat(xi, -32768, 32767) && h[5][kS + i] == sat(yi, -32768, 32767);
            for (int j = 2 * i; j < 2 * i + 2; ++j) {
                const std::int64_t pj = p[j], qj = q[j], pq = pj * qj;
                ok = ok && h[0][j] == sat(pj + qj, -32768, 32767) && h[1][j] == sat(pj - qj, -32768, 32767) &&
                     h[2][j] == static_cast<std::int32_t>(std::floor(static_cast<double>(pq) / 65536.0)) &&
                     h[3][j] == sat(static_cast<std::int64_t>(std::floor((static_cast<double>(pq) + 16384.0) / 32768.0)), -32768, 32767) &&
                     static_cast<std::uint16_t>(h[4][j]) == static_cast<std::uint16_t>(static_cast<std::uint64_t>(pq) & 0xFFFFu);
            }
            if (!ok && bad++ < 3) MESSAGE("x=", x[i], " y=", y[i], " (lane ", i, ")");
        }
    }
    CHECK(bad == 0);
}

TEST_CASE("lanes: scalar extremes stated in simd_scalar.h") {
    const float nan = std::nanf("");
    float r[kS];
    sc::store(r, sc::min(sc::set1_f32(nan), sc::set1_f32(1.0f)));
    CHECK(r[0] == 1.0f);
    sc::store(r, sc::min(sc::set1_f32(1.0f), sc::set1_f32(nan)));
    CHECK(std::isnan(r[0]));
    sc::store(r, sc::min(sc::set1_f32(-0.0f), sc::set1_f32(0.0f)));
    CHECK(f2w(r[0]) == 0u);
    sc::store(r, sc::floor(sc::set1_f32(-0.0f)));
    CHECK(f2w(r[0]) == 0x80000000u);
    std::int32_t i[kS];
    sc::store(i, sc::trunc_i32(sc::set1_f32(nan)));
    CHECK(i[0] == INT32_MIN);
    sc::store(i, sc::trunc_i32(sc::set1_f32(3e9f)));
    CHECK(i[0] == INT32_MIN);
    const float halves[kS] = {0.5f, 1.5f, 2.5f, -2.5f};
    sc::store(i, sc::round_i32(sc::load_f32(halves)));
    CHECK(i[0] == 0);
    CHECK(i[1] == 2);
    CHECK(i[2] == 2);
    CHECK(i[3] == -2);
    sc::store(i, sc::abs(sc::set1_i32(INT32_MIN)));
    CHECK(i[0] == INT32_MIN);
    std::int16_t h[2 * kS];
    sc::store(h, sc::mulhrs(sc::set1_i16(INT16_MIN), sc::set1_i16(INT16_MIN)));
    CHECK(h[0] == 32767);
    sc::store(h, sc::mulhrs(sc::set1_i16(INT16_MIN), sc::set1_i16(32767)));
    CHECK(h[0] == -32767);
    CHECK(sc::movemask(sc::mask_from_bits(0x5u)) == 0x5u);
    CHECK(sc::movemask(sc::mask_first_n(3)) == 0x7u);
    CHECK(sc::movemask(sc::mask_first_n(-1)) == 0u);
}
