// Four fast-path triangles set up at once in AVX2 lanes (setup_lanes.h): one lane per
// triangle, the operations of raster.cpp's fast_vertex and setup_triangle (no varyings) in
// the same order, so that every double, float and integer is bit-identical:
//  - IEEE double division, multiply, add and compare, and the double -> float and
//    int32 -> double conversions, round identically in a lane and in a scalar register;
//    no FMA (-ffp-contract=off, and no FMA intrinsic here);
//  - integer edge set-up in 64-bit lanes (vpmuldq: 32 x 32 -> 64 bit signed, exact);
//  - the area in double: |dX|, |dY| < 2^(kCoordBits + 1) (snapped coordinates are within
//    +-2^kCoordBits), so each product (< 2^48) and their difference (< 2^49) are exact
//    doubles, and its sign and value are those of setup_triangle's int64 area2.
#include "pixlit/config.h"

#if PIXLIT_ENABLE_AVX2

#include <immintrin.h>

#include <cstddef>

#include "setup_lanes.h"

namespace pixlit::raster::detail {

namespace {

// Record byte offsets written below (a change of TriangleRecord breaks the build here).
static_assert(offsetof(TriangleRecord, min_x) == 0 && offsetof(TriangleRecord, min_y) == 2 &&
                  offsetof(TriangleRecord, max_x) == 4 && offsetof(TriangleRecord, max_y) == 6,
              "bounds: 4 int16 at 0");
static_assert(offsetof(TriangleRecord, ea) == 8 && offsetof(TriangleRecord, eb) == 20 &&
                  offsetof(TriangleRecord, ec_lo) == 32 && offsetof(TriangleRecord, zt) == 44 &&
                  offsetof(TriangleRecord, zdx) == 48 && offsetof(TriangleRecord, zdy) == 52,
              "ea, eb, ec_lo, zt, zdx, zdy: 16 dwords at 8");
static_assert(offsetof(TriangleRecord, front_facing) == 56 && offsetof(TriangleRecord, small) == 57 &&
                  offsetof(TriangleRecord, ec_hi) == 58 && sizeof(bool) == 1,
              "front, small, ec_hi: 8 bytes at 56");
static_assert(offsetof(TriangleRecord, ref_x) == 64 && offsetof(TriangleRecord, ref_y) == 68, "ref at 64");
static_assert(offsetof(TriangleRecord, w_min) == 100 && sizeof(float) == 4, "w_min at 100");
static_assert(offsetof(TriangleRecord, bin_tile) == 96, "bin_tile at 96");
static_assert(offsetof(TriangleRecord, z) == 104 && offsetof(PlaneSetup, dx) == 8 && offsetof(PlaneSetup, dy) == 16,
              "z plane: 3 doubles at 104");

// Eight dword rows -> lane l's 8 dwords (r0[l], ..., r7[l]) at p[l] + off: the 4 x 4
// transpose in each 128-bit half of (r0..r3 | r4..r7).
inline void store_rows8(std::uint8_t* const p[4], __m128i r0, __m128i r1, __m128i r2, __m128i r3, __m128i r4,
                        __m128i r5, __m128i r6, __m128i r7, std::size_t off) noexcept {
    const __m256i y0 = _mm256_inserti128_si256(_mm256_castsi128_si256(r0), r4, 1);
    const __m256i y1 = _mm256_inserti128_si256(_mm256_castsi128_si256(r1), r5, 1);
    const __m256i y2 = _mm256_inserti128_si256(_mm256_castsi128_si256(r2), r6, 1);
    const __m256i y3 = _mm256_inserti128_si256(_mm256_castsi128_si256(r3), r7, 1);
    const __m256i t0 = _mm256_unpacklo_epi32(y0, y1), t1 = _mm256_unpackhi_epi32(y0, y1);
    const __m256i t2 = _mm256_unpacklo_epi32(y2, y3), t3 = _mm256_unpackhi_epi32(y2, y3);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(p[0] + off), _mm256_unpacklo_epi64(t0, t2));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(p[1] + off), _mm256_unpackhi_epi64(t0, t2));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(p[2] + off), _mm256_unpacklo_epi64(t1, t3));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(p[3] + off), _mm256_unpackhi_epi64(t1, t3));
}

inline void store8(std::uint8_t* p, __m128i v) noexcept { _mm_storel_epi64(reinterpret_cast<__m128i*>(p), v); }
inline void store8h(std::uint8_t* p, __m128i v) noexcept {
    _mm_storeh_pd(reinterpret_cast<double*>(p), _mm_castsi128_pd(v));
}

// Sign-extended int64 lanes of four int32.
inline __m256i wide(__m128i v) noexcept { return _mm256_cvtepi32_epi64(v); }

struct LaneVertex {
    __m128i X, Y;   // snapped Fx24_8
    __m256d z;      // window depth
};

// Per-run constants in every lane, read through a pointer GCC cannot see through
// (hide_consts) so that each is an instruction's memory operand: with the values known, GCC
// rebuilt most of them every group (a move, a vmovd and a shuffle each).
struct LaneConsts {
    __m256d vp_x, vp_y, vp_hw, vp_hh;   // LaneSetup's viewport map
    __m256d depth_n, depth_half;        // and depth map
    __m256d round_magic, sub_one;       // 1.5 2^52, kSubpixelOne
    __m256d minus_one;                  // to_window's lower clamp
    __m256i min_normal, w_range;    // bits(2^-126); bits(FLT_MAX) - bits(2^-126)
    __m256i half_up, half;          // kSubpixelOne / 2 - 1, kSubpixelOne / 2
    __m256i xy0, xy1m1;             // LaneSetup's x0 | y0, x1 - 1 | y1 - 1 (low | high half)
    __m256i small_lim;              // kSmallExtent + 1
    __m128i tiles_x, tile_base;     // LaneSetup's tile grid
    __m128i spare;                  // LaneRun::spare_tile (0 outside a run)
    __m128i flag_front, flag_small; // record bytes 56, 57 as a dword: 1, 0x100
    __m128i w_min;                  // 1.0f: nothing reads 1/w without varyings (setup_triangle)
    __m128i front_flip;             // all ones where LaneSetup::front_flip has the lane's bit
    // 64-bit lanes, all ones where front_flip ^ cull_flip, cull_mask have the lane's bit.
    __m256i cull_flip, cull_mask;
    // Lane l's record offset for accepted mask m: rank * stride where accepted, else the slot
    // after the accepted ones (popcount(m) * stride < 4 strides: inside the group's room).
    std::uint64_t rank_off[16][kSetupLanes];
};

inline LaneConsts make_consts(const LaneSetup& s, std::uint32_t spare, std::size_t stride) noexcept {
    LaneConsts c;
    c.vp_x = _mm256_set1_pd(s.vp_x);
    c.vp_y = _mm256_set1_pd(s.vp_y);
    c.vp_hw = _mm256_set1_pd(s.vp_hw);
    c.vp_hh = _mm256_set1_pd(s.vp_hh);
    c.depth_n = _mm256_set1_pd(s.depth_n);
    c.depth_half = _mm256_set1_pd(s.depth_half);
    c.round_magic = _mm256_set1_pd(6755399441055744.0);
    c.sub_one = _mm256_set1_pd(static_cast<double>(kSubpixelOne));
    c.minus_one = _mm256_set1_pd(-1.0);
    c.min_normal = _mm256_set1_epi32(0x00800000);
    c.w_range = _mm256_set1_epi32(0x7F7FFFFF - 0x00800000);
    c.half_up = _mm256_set1_epi32(kSubpixelOne / 2 - 1);
    c.half = _mm256_set1_epi32(kSubpixelOne / 2);
    c.xy0 = _mm256_setr_m128i(_mm_set1_epi32(s.x0), _mm_set1_epi32(s.y0));
    c.xy1m1 = _mm256_setr_m128i(_mm_set1_epi32(s.x1 - 1), _mm_set1_epi32(s.y1 - 1));
    c.small_lim = _mm256_set1_epi32(kSmallExtent + 1);
    c.tiles_x = _mm_set1_epi32(s.tiles_x);
    c.tile_base = _mm_set1_epi32(s.tile_base);
    c.spare = _mm_set1_epi32(static_cast<int>(spare));
    c.flag_front = _mm_set1_epi32(1);
    c.flag_small = _mm_set1_epi32(0x100);
    c.w_min = _mm_castps_si128(_mm_set1_ps(1.0f));
    const __m128i bits = _mm_setr_epi32(1, 2, 4, 8);
    c.front_flip = _mm_cmpeq_epi32(_mm_and_si128(_mm_set1_epi32(static_cast<int>(s.front_flip)), bits), bits);
    const __m256i bits64 = _mm256_setr_epi64x(1, 2, 4, 8);
    c.cull_flip = _mm256_cmpeq_epi64(
        _mm256_and_si256(_mm256_set1_epi64x(static_cast<long long>(s.front_flip ^ s.cull_flip)), bits64), bits64);
    c.cull_mask = _mm256_cmpeq_epi64(_mm256_and_si256(_mm256_set1_epi64x(static_cast<long long>(s.cull_mask)), bits64), bits64);
    for (unsigned m = 0; m < 16; ++m) {
        const unsigned n = static_cast<unsigned>(_mm_popcnt_u32(m));
        for (unsigned l = 0, rank = 0; l < kSetupLanes; ++l) {
            const bool a = ((m >> l) & 1u) != 0;
            c.rank_off[m][l] = (a ? rank : n) * stride;
            rank += a ? 1u : 0u;
        }
    }
    return c;
}

// &c, as a value GCC does not know (it still knows that c is read).
inline const LaneConsts* hide_consts(const LaneConsts& c) noexcept {
    const LaneConsts* p = &c;
#if defined(__GNUC__)
    __asm__("" : "+r"(p) : "m"(c));
#endif
    return p;
}

inline __m128i ld(const __m128i& v) noexcept { return _mm_load_si128(&v); }
inline __m256d ld(const __m256d& v) noexcept { return _mm256_load_pd(reinterpret_cast<const double*>(&v)); }
inline __m256i ld(const __m256i& v) noexcept { return _mm256_load_si256(&v); }
inline __m128i ld_low(const __m256i& v) noexcept { return _mm_load_si128(reinterpret_cast<const __m128i*>(&v)); }

// raster.cpp's fast_inside on x, y, z, w of four vertices, the same IEEE comparisons:
// fl(|x| / kFastNdc) <= w, fl(|y| / kFastNdc) <= w, |z| <= w, and w's bits in
// [bits(2^-126), bits(FLT_MAX)] (as an unsigned range test: (b - lo) <= hi - lo).
inline __m128i lane_fast(const LaneConsts& c, __m128 x, __m128 y, __m128 z, __m128 w) noexcept {
    const __m128 abs_mask = _mm_castsi128_ps(_mm_set1_epi32(0x7FFFFFFF));
    const __m128 inv = _mm_set1_ps(0.25f);
    static_assert(kLaneFastNdc == 4.0f, "the lanes' fast test scales by 1 / 4");
    const __m128 xy = _mm_and_ps(_mm_cmple_ps(_mm_mul_ps(_mm_and_ps(x, abs_mask), inv), w),
                                 _mm_cmple_ps(_mm_mul_ps(_mm_and_ps(y, abs_mask), inv), w));
    const __m128 zr = _mm_cmple_ps(_mm_and_ps(z, abs_mask), w);
    // Unsigned d <= K: max(d, K) == K.
    const __m128i d = _mm_sub_epi32(_mm_castps_si128(w), ld_low(c.min_normal));
    const __m128i k = ld_low(c.w_range);
    const __m128i in = _mm_cmpeq_epi32(_mm_max_epu32(d, k), k);
    return _mm_and_si128(in, _mm_castps_si128(_mm_and_ps(xy, zr)));
}

// lane_fast on two vertices' lanes at once (the same comparisons, lane by lane).
inline __m256i lane_fast2(const LaneConsts& c, __m256 x, __m256 y, __m256 z, __m256 w) noexcept {
    const __m256 abs_mask = _mm256_castsi256_ps(_mm256_set1_epi32(0x7FFFFFFF));
    const __m256 inv = _mm256_set1_ps(0.25f);
    const __m256 xy = _mm256_and_ps(_mm256_cmp_ps(_mm256_mul_ps(_mm256_and_ps(x, abs_mask), inv), w, _CMP_LE_OS),
                                    _mm256_cmp_ps(_mm256_mul_ps(_mm256_and_ps(y, abs_mask), inv), w, _CMP_LE_OS));
    const __m256 zr = _mm256_cmp_ps(_mm256_and_ps(z, abs_mask), w, _CMP_LE_OS);
    const __m256i d = _mm256_sub_epi32(_mm256_castps_si256(w), ld(c.min_normal));
    const __m256i k = ld(c.w_range);
    const __m256i in = _mm256_cmpeq_epi32(_mm256_max_epu32(d, k), k);
    return _mm256_and_si256(in, _mm256_castps_si256(_mm256_and_ps(xy, zr)));
}

// Vertex i of the four triangles in the low halves, vertex j in the high halves, transposed
// (data movement only).
struct LanePair {
    __m256 x, y, z, w;
};
inline LanePair load_pair(const float* const pi[kSetupLanes], const float* const pj[kSetupLanes]) noexcept {
    const __m256 r0 = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(pi[0])), _mm_loadu_ps(pj[0]), 1);
    const __m256 r1 = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(pi[1])), _mm_loadu_ps(pj[1]), 1);
    const __m256 r2 = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(pi[2])), _mm_loadu_ps(pj[2]), 1);
    const __m256 r3 = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(pi[3])), _mm_loadu_ps(pj[3]), 1);
    const __m256d t0 = _mm256_castps_pd(_mm256_unpacklo_ps(r0, r1)), t1 = _mm256_castps_pd(_mm256_unpacklo_ps(r2, r3));
    const __m256d t2 = _mm256_castps_pd(_mm256_unpackhi_ps(r0, r1)), t3 = _mm256_castps_pd(_mm256_unpackhi_ps(r2, r3));
    LanePair q;
    q.x = _mm256_castpd_ps(_mm256_unpacklo_pd(t0, t1));
    q.y = _mm256_castpd_ps(_mm256_unpackhi_pd(t0, t1));
    q.z = _mm256_castpd_ps(_mm256_unpacklo_pd(t2, t3));
    q.w = _mm256_castpd_ps(_mm256_unpackhi_pd(t2, t3));
    return q;
}

// Bits set in a lane mask (this TU is compiled with -mpopcnt).
inline unsigned count4(unsigned mask) noexcept { return static_cast<unsigned>(_mm_popcnt_u32(mask)); }

// fast_vertex of a vertex of the four triangles from its x (r0), y, z, w (r3), less the
// fast test.
inline LaneVertex lane_vertex(const LaneConsts& c, __m128 r0, __m128 r1, __m128 r2, __m128 r3) noexcept {
    LaneVertex v;
    const __m256d one = _mm256_set1_pd(1.0);
    const __m256d rw = _mm256_div_pd(one, _mm256_cvtps_pd(r3));
    const __m256d nx = _mm256_mul_pd(_mm256_cvtps_pd(r0), rw);
    const __m256d ny = _mm256_mul_pd(_mm256_cvtps_pd(r1), rw);
    __m256d nz = _mm256_mul_pd(_mm256_cvtps_pd(r2), rw);
    // to_window's clamp, on finite nz: max(nz, -1) = (nz < -1 ? -1 : nz), then the upper.
    nz = _mm256_max_pd(nz, ld(c.minus_one));
    nz = _mm256_min_pd(nz, one);
    const __m256d fx = _mm256_add_pd(ld(c.vp_x), _mm256_mul_pd(_mm256_add_pd(nx, one), ld(c.vp_hw)));
    const __m256d fy = _mm256_add_pd(ld(c.vp_y), _mm256_mul_pd(_mm256_sub_pd(one, ny), ld(c.vp_hh)));
    // round_even: (v + 1.5 2^52) - 1.5 2^52, then an exact conversion of the integer.
    const __m256d rx = _mm256_sub_pd(_mm256_add_pd(_mm256_mul_pd(fx, ld(c.sub_one)), ld(c.round_magic)), ld(c.round_magic));
    const __m256d ry = _mm256_sub_pd(_mm256_add_pd(_mm256_mul_pd(fy, ld(c.sub_one)), ld(c.round_magic)), ld(c.round_magic));
    v.X = _mm256_cvttpd_epi32(rx);
    v.Y = _mm256_cvttpd_epi32(ry);
    v.z = _mm256_add_pd(ld(c.depth_n), _mm256_mul_pd(ld(c.depth_half), _mm256_add_pd(nz, one)));
    return v;
}

inline __m128i blend32(__m128i a, __m128i b, __m128i mask) noexcept {   // mask ? b : a
    // blendvps, not pblendvb: GCC forms the byte mask again with a compare (one more a group).
    return _mm_castps_si128(_mm_blendv_ps(_mm_castsi128_ps(a), _mm_castsi128_ps(b), _mm_castsi128_ps(mask)));
}

struct LaneEdge {
    __m128i A, B;      // int32
    __m128i lo, hi;    // c = floor(C' / 256): low dword, high dword (fits int16)
};

// Edge from (Xi, Yi) to (Xj, Yj) as setup_triangle forms it.
inline LaneEdge lane_edge(__m128i Xi, __m128i Yi, __m128i Xj, __m128i Yj) noexcept {
    LaneEdge e;
    e.A = _mm_sub_epi32(Yi, Yj);
    e.B = _mm_sub_epi32(Xj, Xi);
    // C = -A Xi - B Yi, exact in int64 (|A|, |B| < 2^25, |Xi|, |Yi| < 2^24).
    const __m256i prod = _mm256_add_epi64(_mm256_mul_epi32(wide(e.A), wide(Xi)), _mm256_mul_epi32(wide(e.B), wide(Yi)));
    // owned = A > 0 || (A == 0 && B > 0); bias = owned ? 0 : 1 = 1 + owned's mask (0 or -1).
    const __m128i zero = _mm_setzero_si128();
    const __m128i owned = _mm_or_si128(_mm_cmpgt_epi32(e.A, zero),
                                       _mm_and_si128(_mm_cmpeq_epi32(e.A, zero), _mm_cmpgt_epi32(e.B, zero)));
    // C' = 128 (A + B) + C - bias (A + B fits int32). floor(C' / 256) for |C'| < 2^62 without
    // an arithmetic 64-bit shift (AVX2 has none): (C' + 2^62) >> 8 (logical, of a
    // non-negative value) - 2^54, with C' + 2^62 = 128 (A + B) + (2^62 - 1) - prod - mask:
    // int64 sums that wrap alike in any order, and the value fits.
    const __m256i Cq = _mm256_sub_epi64(
        _mm256_sub_epi64(_mm256_add_epi64(_mm256_slli_epi64(wide(_mm_add_epi32(e.A, e.B)), kSubpixelBits - 1),
                                          _mm256_set1_epi64x((std::int64_t{1} << 62) - 1)),
                         prod),
        wide(owned));
    const __m256i q = _mm256_sub_epi64(_mm256_srli_epi64(Cq, kSubpixelBits),
                                       _mm256_set1_epi64x(std::int64_t{1} << (62 - kSubpixelBits)));
    // Both dword halves from one extract (two shuffles; the permutes took an index load each).
    const __m128 q0 = _mm_castsi128_ps(_mm256_castsi256_si128(q)), q1 = _mm_castsi128_ps(_mm256_extracti128_si256(q, 1));
    e.lo = _mm_castps_si128(_mm_shuffle_ps(q0, q1, _MM_SHUFFLE(2, 0, 2, 0)));
    e.hi = _mm_castps_si128(_mm_shuffle_ps(q0, q1, _MM_SHUFFLE(3, 1, 3, 1)));
    return e;
}

}  // namespace

// |C'| < 2^(2 kCoordBits + 2) (raster.h's set-up bound) is well inside lane_edge's 2^62.
static_assert(2 * kCoordBits + 2 < 62, "edge C' range of the lanes' floor");

#if defined(__GNUC__)
#define PIXLIT_LANES_INLINE __attribute__((always_inline)) inline
#else
#define PIXLIT_LANES_INLINE inline
#endif

// A group's clip-space vertices from its vertex pointers (p[i][l] is vertex i, x, y, z, w
// floats, of triangle l): vertices 0 and 1 loaded and transposed in one set of 256-bit
// registers (low halves vertex 0), vertex 2 in 128-bit registers.
struct LaneInput {
    LanePair q01;
    __m128 x2, y2, z2, w2;
};
inline LaneInput lane_input(const float* const p[3][kSetupLanes]) noexcept {
    LaneInput in;
    in.q01 = load_pair(p[0], p[1]);
    in.x2 = _mm_loadu_ps(p[2][0]);
    in.y2 = _mm_loadu_ps(p[2][1]);
    in.z2 = _mm_loadu_ps(p[2][2]);
    in.w2 = _mm_loadu_ps(p[2][3]);
    _MM_TRANSPOSE4_PS(in.x2, in.y2, in.z2, in.w2);
    return in;
}

// Whether every vertex of the group passes raster.cpp's fast test (*). The callers test it
// before lanes_body, so that the run's loop has no flag to test after the body.
inline bool lanes_fast(const LaneConsts& c, const LaneInput& in) noexcept {
    const __m256i fast01 = lane_fast2(c, in.q01.x, in.q01.y, in.q01.z, in.q01.w);
    const __m128i fast2 = lane_fast(c, in.x2, in.y2, in.z2, in.w2);
    const __m128i fast = _mm_and_si128(_mm_and_si128(_mm256_castsi256_si128(fast01), _mm256_extracti128_si256(fast01, 1)), fast2);
    return _mm_movemask_ps(_mm_castsi128_ps(fast)) == 0xF;
}

// The whole set-up of a group that passed lanes_fast (inline in setup_group_avx2 and
// setup_run_avx2). kBin (setup_run_avx2): also counts the accepted records' bins in run's
// tile_count and adds those beyond one a record to *extra_bins, and the lanes not accepted
// store to rec0 + accepted * stride (scratch is unused).
template <bool kBin>
PIXLIT_LANES_INLINE LaneResult lanes_body(const LaneConsts& c, const LaneInput& in, std::uint8_t* rec0,
                                          std::size_t stride, std::uint8_t* scratch, const LaneRun* run = nullptr,
                                          std::size_t* extra_bins = nullptr, __m256i* counts = nullptr) noexcept {
    const LanePair& q01 = in.q01;
    const LaneVertex v0 = lane_vertex(c, _mm256_castps256_ps128(q01.x), _mm256_castps256_ps128(q01.y),
                                      _mm256_castps256_ps128(q01.z), _mm256_castps256_ps128(q01.w));
    LaneVertex v1 = lane_vertex(c, _mm256_extractf128_ps(q01.x, 1), _mm256_extractf128_ps(q01.y, 1),
                                _mm256_extractf128_ps(q01.z, 1), _mm256_extractf128_ps(q01.w, 1));
    LaneVertex v2 = lane_vertex(c, in.x2, in.y2, in.z2, in.w2);

    const __m256d fdX1 = _mm256_cvtepi32_pd(_mm_sub_epi32(v1.X, v0.X));
    const __m256d fdY1 = _mm256_cvtepi32_pd(_mm_sub_epi32(v1.Y, v0.Y));
    const __m256d fdX2 = _mm256_cvtepi32_pd(_mm_sub_epi32(v2.X, v0.X));
    const __m256d fdY2 = _mm256_cvtepi32_pd(_mm_sub_epi32(v2.Y, v0.Y));
    const __m256d area = _mm256_sub_pd(_mm256_mul_pd(fdX1, fdY2), _mm256_mul_pd(fdX2, fdY1));
    const __m256d zero_d = _mm256_setzero_pd();
    const __m256d zero_lanes = _mm256_cmp_pd(area, zero_d, _CMP_EQ_OQ);
    const unsigned zero_area = static_cast<unsigned>(_mm256_movemask_pd(zero_lanes));
    const __m256d neg_d = _mm256_cmp_pd(area, zero_d, _CMP_LT_OQ);
    // The z plane through the snapped vertices right after the area, so that the differences
    // and the depths die here (formed after the edges, GCC kept them across: 1.25 a triangle
    // more). setup_triangle's zdx numerator d1 fdY2 - d2 fdY1 and zdy's d2 fdX1 - d1 fdX2 on the
    // ordered vertices. From the loaded ones (d1, d2, fdX1 .. fdY2 before the swap): where
    // vertices 1 and 2 were swapped, each numerator's two products trade places, so it is
    // fl(q - p) for the loaded fl(p - q), the same products and subtraction (bit-identical,
    // a zero's sign too). Two subtractions and a blend a numerator, where the ordered
    // differences took four subtractions and conversions and the z's swap two blends.
    const __m256d d1 = _mm256_sub_pd(v1.z, v0.z), d2 = _mm256_sub_pd(v2.z, v0.z);
    const __m256d px = _mm256_mul_pd(d1, fdY2), qx = _mm256_mul_pd(d2, fdY1);
    const __m256d py = _mm256_mul_pd(d2, fdX1), qy = _mm256_mul_pd(d1, fdX2);
    const __m256d nx = _mm256_blendv_pd(_mm256_sub_pd(px, qx), _mm256_sub_pd(qx, px), neg_d);
    const __m256d ny = _mm256_blendv_pd(_mm256_sub_pd(py, qy), _mm256_sub_pd(qy, py), neg_d);
    // |area2| as a double: exact (see the top of the file).
    const __m256d area_abs = _mm256_andnot_pd(_mm256_set1_pd(-0.0), area);
    const __m256d inv_area = _mm256_div_pd(_mm256_set1_pd(1.0), area_abs);
    const __m256d zdx = _mm256_mul_pd(nx, inv_area);
    const __m256d zdy = _mm256_mul_pd(ny, inv_area);
    // The face rules without branches, in the lanes (LaneSetup's masks: culled = (ccw ^
    // front_flip ^ cull_flip) & cull_mask & ~zero_area).
    const __m256i culled_lanes = _mm256_andnot_si256(
        _mm256_castpd_si256(zero_lanes),
        _mm256_and_si256(_mm256_xor_si256(_mm256_castpd_si256(neg_d), ld(c.cull_flip)), ld(c.cull_mask)));
    const unsigned culled = static_cast<unsigned>(_mm256_movemask_pd(_mm256_castsi256_pd(culled_lanes)));
    // A run counts the zero-area and culled lanes in a vector: less 1 in a lane's low dword
    // where zero area, in its high dword where culled (a blend and a subtraction a group;
    // the two popcounts, their xors, a shift and the adds were 7).
    if constexpr (kBin)
        *counts = _mm256_sub_epi32(*counts, _mm256_blend_epi32(_mm256_castpd_si256(zero_lanes), culled_lanes, 0xAA));

    // Bounds (independent of the vertex order).
    // X in the low halves, Y in the high halves: both axes an instruction.
    const __m256i xy_0 = _mm256_setr_m128i(v0.X, v0.Y), xy_1 = _mm256_setr_m128i(v1.X, v1.Y);
    const __m256i xy_2 = _mm256_setr_m128i(v2.X, v2.Y);
    const __m256i min_XY = _mm256_min_epi32(xy_0, _mm256_min_epi32(xy_1, xy_2));
    const __m256i max_XY = _mm256_max_epi32(xy_0, _mm256_max_epi32(xy_1, xy_2));
    const __m256i p0 = _mm256_max_epi32(_mm256_srai_epi32(_mm256_add_epi32(min_XY, ld(c.half_up)), kSubpixelBits), ld(c.xy0));
    const __m256i p1 = _mm256_min_epi32(_mm256_srai_epi32(_mm256_sub_epi32(max_XY, ld(c.half)), kSubpixelBits), ld(c.xy1m1));
    const __m256i gt = _mm256_cmpgt_epi32(p0, p1);
    const unsigned empty = static_cast<unsigned>(_mm_movemask_ps(
        _mm_castsi128_ps(_mm_or_si128(_mm256_castsi256_si128(gt), _mm256_extracti128_si256(gt, 1)))));
    const unsigned accepted = ~(zero_area | culled | empty) & 0xFu;
    // No return where no lane is accepted (rare): such a group stores to scratch (or, in a
    // run, to the next slot) and counts at
    // the spare counter only. With that return GCC kept more values on the stack (22
    // instructions a group).
    const __m256i small_xy = _mm256_cmpgt_epi32(ld(c.small_lim), _mm256_sub_epi32(max_XY, min_XY));
    const __m128i small = _mm_and_si128(_mm256_castsi256_si128(small_xy), _mm256_extracti128_si256(small_xy, 1));

    // Order so that the area is positive: swap vertices 1 and 2 where it is negative (X and
    // Y here; the z plane below forms the ordered vertices' values from the loaded ones).
    // neg_d's lanes as dwords by a conversion: an all-ones double is a quiet NaN, whose float
    // (the payload's top bits kept) is all ones; 0.0 gives 0 (a permute took an index load).
    const __m128i neg = _mm_castps_si128(_mm256_cvtpd_ps(neg_d));
    {
        const __m128i X1 = v1.X, Y1 = v1.Y;
        v1.X = blend32(v1.X, v2.X, neg);
        v1.Y = blend32(v1.Y, v2.Y, neg);
        v2.X = blend32(v2.X, X1, neg);
        v2.Y = blend32(v2.Y, Y1, neg);
    }
    // The edges, then the records' bytes 0..71 (the z plane is formed above): the vertices'
    // X and Y and the edges die there (GCC spilled what lived across the z plane or bin_tile).
    const LaneEdge e0 = lane_edge(v0.X, v0.Y, v1.X, v1.Y);
    const LaneEdge e1 = lane_edge(v1.X, v1.Y, v2.X, v2.Y);
    const LaneEdge e2 = lane_edge(v2.X, v2.Y, v0.X, v0.Y);
    // Lane l's record: rec0 + rank * stride, or (not accepted) scratch or the slot after.
    // In a run, the other lanes store to the slot after the accepted records (LaneRun): four
    // loads and adds from the table, where the ranks took three branches and their moves. A
    // single group (setup_group_avx2) writes no byte outside its accepted records.
    std::uint8_t* dst[kSetupLanes];
    if constexpr (kBin) {
        for (int l = 0; l < kSetupLanes; ++l) dst[l] = rec0 + c.rank_off[accepted][l];
    } else {
        std::uint8_t* q = rec0;
        for (int l = 0; l < kSetupLanes; ++l) {
            const bool a = ((accepted >> l) & 1u) != 0;
            dst[l] = a ? q : scratch;
            q += a ? stride : 0u;
        }
    }

    // Bytes 0..63 as 16 dwords a lane: the bounds as int16 pairs, ea, eb, ec_lo, zt, zdx,
    // zdy, front and small as bytes 0 / 1 and ec_hi[0..2] (every value fits int16: packs
    // is exact).
    const __m256i PQ = _mm256_packs_epi32(p0, p1);   // (min_x, max_x) | (min_y, max_y) as int16
    const __m128i P = _mm256_castsi256_si128(PQ), Q = _mm256_extracti128_si256(PQ, 1);
    store_rows8(dst, _mm_unpacklo_epi16(P, Q), _mm_unpackhi_epi16(P, Q), e0.A, e1.A, e2.A, e0.B, e1.B, e2.B, 0);
    {
        const __m128i lo = _mm_unpacklo_epi32(v0.X, v0.Y), hi = _mm_unpackhi_epi32(v0.X, v0.Y);
        store8(dst[0] + 64, lo);
        store8h(dst[1] + 64, lo);
        store8(dst[2] + 64, hi);
        store8h(dst[3] + 64, hi);
    }
    // Bytes 32..63 right after the first 32, so that the edges' C halves, neg and small die
    // here (stored after bin_tile and the bin counts: 2.0 a triangle more). traverse.inl's
    // tile_plane for the tile that holds (min_x, min_y), as setup_triangle does.
    const __m256i tile_mask = _mm256_set1_epi32(~(kTileSize - 1));   // (v >> kTileShift) * kTileSize
    const __m256i TXY = _mm256_sub_epi32(
        _mm256_add_epi32(_mm256_slli_epi32(_mm256_and_si256(p0, tile_mask), kSubpixelBits), ld(c.half)), xy_0);
    const __m256d TX = _mm256_cvtepi32_pd(_mm256_castsi256_si128(TXY));
    const __m256d TY = _mm256_cvtepi32_pd(_mm256_extracti128_si256(TXY, 1));
    const __m256d zt = _mm256_add_pd(_mm256_add_pd(v0.z, _mm256_mul_pd(zdx, TX)), _mm256_mul_pd(zdy, TY));
    const __m256d sub = ld(c.sub_one);
    const __m128i zt_f = _mm_castps_si128(_mm256_cvtpd_ps(zt));
    const __m128i zdx_f = _mm_castps_si128(_mm256_cvtpd_ps(_mm256_mul_pd(zdx, sub)));
    const __m128i zdy_f = _mm_castps_si128(_mm256_cvtpd_ps(_mm256_mul_pd(zdy, sub)));

    // front's lanes: the ccw lanes (neg) flipped by front_flip's.
    const __m128i front_b = _mm_xor_si128(neg, ld(c.front_flip));
    const __m128i flags = _mm_or_si128(_mm_and_si128(front_b, ld(c.flag_front)), _mm_and_si128(small, ld(c.flag_small)));
    const __m128i F = _mm_packs_epi32(flags, e1.hi), G = _mm_packs_epi32(e0.hi, e2.hi);
    store_rows8(dst, e0.lo, e1.lo, e2.lo, zt_f, zdx_f, zdy_f, _mm_unpacklo_epi16(F, G), _mm_unpackhi_epi16(F, G), 32);
    // bin_tile as setup_triangle forms it: the tile of a record whose bounds lie in one,
    // else kBinManyTiles (the compares' all-ones lanes select the index).
    const __m256i t0 = _mm256_srai_epi32(p0, kTileShift);
    const __m128i tx0 = _mm256_castsi256_si128(t0), ty0 = _mm256_extracti128_si256(t0, 1);
    const __m256i same = _mm256_cmpeq_epi32(t0, _mm256_srai_epi32(p1, kTileShift));
    const __m128i one_tile = _mm_and_si128(_mm256_castsi256_si128(same), _mm256_extracti128_si256(same, 1));
    const __m128i tile = _mm_sub_epi32(_mm_add_epi32(_mm_mullo_epi32(ty0, ld(c.tiles_x)), tx0), ld(c.tile_base));
    const __m128i bin_tile = _mm_or_si128(tile, _mm_xor_si128(one_tile, _mm_set1_epi32(-1)));
    static_assert(kBinManyTiles == 0xFFFFFFFFu, "bin_tile: all ones for several tiles");

    if constexpr (kBin) {
        // One-tile accepted lanes add 1 at their bin_tile, the others 1 at the run's spare
        // counter (a blend and four adds of 1, where the others added 0 at tile 0: the
        // amounts were four more extracts).
        const __m128i lane_bits = _mm_setr_epi32(1, 2, 4, 8);
        const __m128i good = _mm_and_si128(
            one_tile, _mm_cmpeq_epi32(_mm_and_si128(_mm_set1_epi32(static_cast<int>(accepted)), lane_bits), lane_bits));
        const __m128i at = _mm_blendv_epi8(ld(c.spare), tile, good);
        std::uint32_t* const tc = run->tile_count;
        // Unsigned indices (at >= 0): the extract's zero extension, no sign extension.
        ++tc[static_cast<std::uint32_t>(_mm_cvtsi128_si32(at))];
        ++tc[static_cast<std::uint32_t>(_mm_extract_epi32(at, 1))];
        ++tc[static_cast<std::uint32_t>(_mm_extract_epi32(at, 2))];
        ++tc[static_cast<std::uint32_t>(_mm_extract_epi32(at, 3))];
    }

    {
        // Bytes 96..127 as four 64-bit rows (bin_tile | w_min, the z plane's p0, dx, dy) in one
        // 32-byte store a lane.
        const __m256d bw = _mm256_castsi256_pd(_mm256_setr_m128i(_mm_unpacklo_epi32(bin_tile, ld(c.w_min)),
                                                                 _mm_unpackhi_epi32(bin_tile, ld(c.w_min))));
        const __m256d t0l = _mm256_unpacklo_pd(bw, v0.z), t0h = _mm256_unpackhi_pd(bw, v0.z);
        const __m256d t1l = _mm256_unpacklo_pd(zdx, zdy), t1h = _mm256_unpackhi_pd(zdx, zdy);
        _mm256_storeu_pd(reinterpret_cast<double*>(dst[0] + 96), _mm256_permute2f128_pd(t0l, t1l, 0x20));
        _mm256_storeu_pd(reinterpret_cast<double*>(dst[1] + 96), _mm256_permute2f128_pd(t0h, t1h, 0x20));
        _mm256_storeu_pd(reinterpret_cast<double*>(dst[2] + 96), _mm256_permute2f128_pd(t0l, t1l, 0x31));
        _mm256_storeu_pd(reinterpret_cast<double*>(dst[3] + 96), _mm256_permute2f128_pd(t0h, t1h, 0x31));
    }

    if constexpr (kBin) {
        // Records over several tiles: their first tile's index (tile, as for the one-tile
        // lanes) and tile columns and rows less one from the bounds' registers (the values
        // count_record_bins reads back from the record's int16 bounds).
        const unsigned many = accepted & ~static_cast<unsigned>(_mm_movemask_ps(_mm_castsi128_ps(one_tile)));
        if (many != 0) {
            alignas(32) std::uint32_t d[2][kSetupLanes];
            alignas(16) std::uint32_t first[kSetupLanes];
            _mm_store_si128(reinterpret_cast<__m128i*>(first), tile);
            _mm256_store_si256(reinterpret_cast<__m256i*>(d), _mm256_sub_epi32(_mm256_srai_epi32(p1, kTileShift), t0));
#pragma GCC unroll 4
            for (int l = 0; l < kSetupLanes; ++l)
                if (((many >> l) & 1u) != 0)
                    *extra_bins += count_bins_at(run->tile_count + first[l], run->tiles_x, d[0][l], d[1][l]) - 1;
        }
    }
    return LaneResult{true, count4(accepted), count4(zero_area), count4(culled)};
}

namespace {

// p[i][l] = positions + ix[3 l + i] * stride for the group's 12 indices ix[0..12) (reads
// exactly those): the products in 64-bit lanes (index < 2^32, stride < 2^31: exact), the same
// addresses as raster.cpp's one-triangle path forms.
template <class Index>
inline void lane_pointers(const LaneSetup& s, const Index* ix, const float* p[3][kSetupLanes]) noexcept {
    // Pointers in index order (flat[k] for index k: three products of four indices, each
    // widened from memory), then p[i][l] = flat[3 l + i] (GCC takes the copies from the
    // registers), where three permutes, shuffles and blends put the indices in vertex order.
    const __m256i st = _mm256_set1_epi64x(static_cast<long long>(s.position_stride));
    const __m256i base = _mm256_set1_epi64x(static_cast<long long>(reinterpret_cast<std::uintptr_t>(s.positions)));
    static_assert(sizeof(const float*) == 8, "pointers in 64-bit lanes");
    alignas(32) const float* flat[3 * kSetupLanes];
    for (int q = 0; q < 3; ++q) {
        __m256i k;   // indices 4 q .. 4 q + 3 as 64-bit lanes
        if constexpr (sizeof(Index) == 2) k = _mm256_cvtepu16_epi64(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(ix + 4 * q)));
        else k = _mm256_cvtepu32_epi64(_mm_loadu_si128(reinterpret_cast<const __m128i*>(ix + 4 * q)));
        _mm256_store_si256(reinterpret_cast<__m256i*>(&flat[4 * q]), _mm256_add_epi64(base, _mm256_mul_epu32(k, st)));
    }
    for (int l = 0; l < kSetupLanes; ++l)
        for (int i = 0; i < 3; ++i) p[i][l] = flat[3 * l + i];
}

}  // namespace

LaneResult setup_group_avx2(const LaneSetup& s, std::int32_t t, std::uint8_t* rec0, std::size_t stride,
                            std::uint8_t* scratch) noexcept {
    const float* p[3][kSetupLanes];
    const std::size_t first = 3u * static_cast<std::size_t>(t);
    if (s.index_u16 != 0) lane_pointers(s, static_cast<const std::uint16_t*>(s.indices) + first, p);
    else lane_pointers(s, static_cast<const std::uint32_t*>(s.indices) + first, p);
    const LaneConsts c = make_consts(s, 0, stride);
    const LaneConsts* const kc = hide_consts(c);
    const LaneInput in = lane_input(p);
    if (!lanes_fast(*kc, in)) return LaneResult{false, 0, 0, 0};
    return lanes_body<false>(*kc, in, rec0, stride, scratch);
}

namespace {

// The sum of four uint64 lanes.
inline std::uint64_t lane_sum(__m256i v) noexcept {
    const __m128i h = _mm_add_epi64(_mm256_castsi256_si128(v), _mm256_extracti128_si256(v, 1));
    return static_cast<std::uint64_t>(_mm_cvtsi128_si64(_mm_add_epi64(h, _mm_unpackhi_epi64(h, h))));
}

template <class Index>
inline void run_groups(const LaneSetup& s, LaneRun& run) noexcept {
    const std::int32_t t0 = run.t;
    constexpr std::size_t stride = sizeof(TriangleRecord);
    std::size_t entries = run.bin_entries;
    std::uint8_t* rec = run.records + run.record_count * stride;
    // The room test as rec + 4 entries <= records + room (both within the batch's space:
    // the caller's room leaves a group's worst case), the record count from rec at the end.
    const std::uint8_t* const limit = run.records + run.room;
    // Zero-area lanes (low dwords) and culled ones (high dwords), a count a lane: at most a
    // run's groups, < 2^29 (t_end < 2^31).
    __m256i counts = _mm256_setzero_si256();
    // The groups [t0, t0 + 4 n) by their first index's pointer (t from it at the end): with t
    // as the loop's counter, GCC kept it on the stack (an add, a load and a compare a group).
    const std::size_t groups =
        run.t_end - t0 >= kSetupLanes ? static_cast<std::size_t>(run.t_end - t0) / kSetupLanes : 0u;
    const Index* const ix0 = static_cast<const Index*>(s.indices) + 3u * static_cast<std::size_t>(t0);
    const Index* const ix_end = ix0 + 3u * kSetupLanes * groups;
    const Index* ix = ix0;
    const LaneConsts consts = make_consts(s, run.spare_tile, stride);
    const LaneConsts* const c = hide_consts(consts);
    for (; ix != ix_end; ix += 3 * kSetupLanes) {
        if (rec + entries * sizeof(std::uint32_t) > limit) break;
        const float* p[3][kSetupLanes];
        lane_pointers(s, ix, p);
        std::size_t extra = 0;
        const LaneInput in = lane_input(p);
        if (!lanes_fast(*c, in)) break;
        const LaneResult r = lanes_body<true>(*c, in, rec, stride, nullptr, &run, &extra, &counts);
        entries += r.accepted + extra;
        rec += r.accepted * stride;
    }
    run.t = t0 + static_cast<std::int32_t>(static_cast<std::size_t>(ix - ix0) / 3u);
    run.record_count = static_cast<std::size_t>(rec - run.records) / stride;
    run.bin_entries = entries;
    const __m256i lo = _mm256_and_si256(counts, _mm256_set1_epi64x(0xFFFFFFFF));
    run.zero_area = lane_sum(lo);
    run.culled = lane_sum(_mm256_srli_epi64(counts, 32));
}

}  // namespace

void setup_run_avx2(const LaneSetup& s, LaneRun& run) noexcept {
    if (s.index_u16 != 0) run_groups<std::uint16_t>(s, run);
    else run_groups<std::uint32_t>(s, run);
}

// The largest of p[0..count) (0 if count <= 0): raster.cpp's any_index_at_least scan, eight
// (or sixteen) indices an instruction. An unsigned maximum is exact in any order.
std::uint32_t max_index_avx2(const std::uint32_t* p, std::int32_t count) noexcept {
    __m256i m = _mm256_setzero_si256();
    std::int32_t i = 0;
    for (; i + 8 <= count; i += 8) m = _mm256_max_epu32(m, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + i)));
    __m128i h = _mm_max_epu32(_mm256_castsi256_si128(m), _mm256_extracti128_si256(m, 1));
    h = _mm_max_epu32(h, _mm_shuffle_epi32(h, 0x4E));
    h = _mm_max_epu32(h, _mm_shuffle_epi32(h, 0xB1));
    std::uint32_t r = static_cast<std::uint32_t>(_mm_cvtsi128_si32(h));
    for (; i < count; ++i) r = p[i] > r ? p[i] : r;
    return r;
}

std::uint32_t max_index_avx2(const std::uint16_t* p, std::int32_t count) noexcept {
    __m256i m = _mm256_setzero_si256();
    std::int32_t i = 0;
    for (; i + 16 <= count; i += 16) m = _mm256_max_epu16(m, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + i)));
    __m128i h = _mm_max_epu16(_mm256_castsi256_si128(m), _mm256_extracti128_si256(m, 1));
    h = _mm_max_epu16(h, _mm_shuffle_epi32(h, 0x4E));
    h = _mm_max_epu16(h, _mm_shuffle_epi32(h, 0xB1));
    h = _mm_max_epu16(h, _mm_srli_epi32(h, 16));
    std::uint32_t r = static_cast<std::uint32_t>(_mm_cvtsi128_si32(h)) & 0xFFFFu;
    for (; i < count; ++i) r = p[i] > r ? p[i] : r;
    return r;
}

}  // namespace pixlit::raster::detail

#endif  // PIXLIT_ENABLE_AVX2
