// The body of a paired lane namespace (simd_pair.h): included inside
// namespace pixlit::simd::<isa>x2 right after `namespace base = ::pixlit::simd::<isa>;`, with
// the base backend's header included before. No include guard and no #include on purpose:
// simd_pair.h and simd_<isa>x2.h include it once per pair namespace.
//
// Every vector is {lo, hi}: lanes [0, base::kLanes) in lo, [base::kLanes, kLanes) in hi, and
// memory order is lo's bytes then hi's (so as_i16/as_i32 and store_bytes keep the API's memory
// order). Lane-wise operations run once per half with no data flowing between the halves: two
// independent instruction streams that an out-of-order core overlaps. The operations whose
// lane order crosses the halves (pack_i16, widen_*, pack_u8, unpack_u8_*, swap_halves,
// movemask, mask_from_bits, mask_first_n, iota, partial memory) follow the documented
// semantics at the doubled width, which tests/platform checks against the scalar backend.

inline constexpr Isa kIsa = base::kIsa;
inline constexpr int kLanes = 2 * base::kLanes;
inline constexpr bool kFlushesDenormals = base::kFlushesDenormals;
// Lanes per half, and true: kernels with ISA-specific helpers apply them to .lo and .hi.
inline constexpr int kHalfLanes = base::kLanes;
inline constexpr bool kPaired = true;

struct F32 { base::F32 lo, hi; };
struct I32 { base::I32 lo, hi; };
struct M32 { base::M32 lo, hi; };
struct I16 { base::I16 lo, hi; };

inline namespace PIXLIT_SIMD_TU_NS {

namespace detail {
// Bytes of one half's vector (I16 and I32 halves have the same size).
inline constexpr int kHalfBytes = 4 * base::kLanes;
PIXLIT_SIMD_INLINE int clamp_lanes(int n) { return n < 0 ? 0 : (n > kLanes ? kLanes : n); }
}  // namespace detail

// ---- memory ----
PIXLIT_SIMD_INLINE F32 load_f32(const float* p) { return {base::load_f32(p), base::load_f32(p + base::kLanes)}; }
PIXLIT_SIMD_INLINE I32 load_i32(const std::int32_t* p) { return {base::load_i32(p), base::load_i32(p + base::kLanes)}; }
PIXLIT_SIMD_INLINE I16 load_i16(const std::int16_t* p) {
    return {base::load_i16(p), base::load_i16(p + 2 * base::kLanes)};
}
PIXLIT_SIMD_INLINE I32 load_bytes(const void* p) {
    const unsigned char* b = static_cast<const unsigned char*>(p);
    return {base::load_bytes(b), base::load_bytes(b + detail::kHalfBytes)};
}
PIXLIT_SIMD_INLINE void store(float* p, F32 a) { base::store(p, a.lo); base::store(p + base::kLanes, a.hi); }
PIXLIT_SIMD_INLINE void store(std::int32_t* p, I32 a) { base::store(p, a.lo); base::store(p + base::kLanes, a.hi); }
PIXLIT_SIMD_INLINE void store(std::int16_t* p, I16 a) { base::store(p, a.lo); base::store(p + 2 * base::kLanes, a.hi); }
PIXLIT_SIMD_INLINE void store_bytes(void* p, I32 a) {
    unsigned char* b = static_cast<unsigned char*>(p);
    base::store_bytes(b, a.lo);
    base::store_bytes(b + detail::kHalfBytes, a.hi);
}

// Partial and masked access: the hi half's pointer is formed only when it has lanes to touch
// (p may point at the last elements of an array).
PIXLIT_SIMD_INLINE F32 load_partial_f32(const float* p, int n) {
    const int k = detail::clamp_lanes(n);
    if (k <= base::kLanes) return {base::load_partial_f32(p, k), base::set1_f32(0.0f)};
    return {base::load_f32(p), base::load_partial_f32(p + base::kLanes, k - base::kLanes)};
}
PIXLIT_SIMD_INLINE I32 load_partial_i32(const std::int32_t* p, int n) {
    const int k = detail::clamp_lanes(n);
    if (k <= base::kLanes) return {base::load_partial_i32(p, k), base::set1_i32(0)};
    return {base::load_i32(p), base::load_partial_i32(p + base::kLanes, k - base::kLanes)};
}
PIXLIT_SIMD_INLINE void store_partial(float* p, F32 a, int n) {
    const int k = detail::clamp_lanes(n);
    if (k <= base::kLanes) {
        base::store_partial(p, a.lo, k);
        return;
    }
    base::store(p, a.lo);
    base::store_partial(p + base::kLanes, a.hi, k - base::kLanes);
}
PIXLIT_SIMD_INLINE void store_partial(std::int32_t* p, I32 a, int n) {
    const int k = detail::clamp_lanes(n);
    if (k <= base::kLanes) {
        base::store_partial(p, a.lo, k);
        return;
    }
    base::store(p, a.lo);
    base::store_partial(p + base::kLanes, a.hi, k - base::kLanes);
}
PIXLIT_SIMD_INLINE void store_masked(float* p, M32 m, F32 a) {
    base::store_masked(p, m.lo, a.lo);
    if (base::any(m.hi)) base::store_masked(p + base::kLanes, m.hi, a.hi);
}
PIXLIT_SIMD_INLINE void store_masked(std::int32_t* p, M32 m, I32 a) {
    base::store_masked(p, m.lo, a.lo);
    if (base::any(m.hi)) base::store_masked(p + base::kLanes, m.hi, a.hi);
}
PIXLIT_SIMD_INLINE I32 load_u8(const std::uint8_t* p) { return {base::load_u8(p), base::load_u8(p + base::kLanes)}; }
PIXLIT_SIMD_INLINE I32 load_u16(const std::uint16_t* p) { return {base::load_u16(p), base::load_u16(p + base::kLanes)}; }
PIXLIT_SIMD_INLINE void store_u8(std::uint8_t* p, I32 a) { base::store_u8(p, a.lo); base::store_u8(p + base::kLanes, a.hi); }
PIXLIT_SIMD_INLINE void store_u16(std::uint16_t* p, I32 a) { base::store_u16(p, a.lo); base::store_u16(p + base::kLanes, a.hi); }

// ---- construction ----
PIXLIT_SIMD_INLINE F32 set1_f32(float x) { return {base::set1_f32(x), base::set1_f32(x)}; }
PIXLIT_SIMD_INLINE I32 set1_i32(std::int32_t x) { return {base::set1_i32(x), base::set1_i32(x)}; }
PIXLIT_SIMD_INLINE I16 set1_i16(std::int16_t x) { return {base::set1_i16(x), base::set1_i16(x)}; }
PIXLIT_SIMD_INLINE I32 iota_i32(std::int32_t b) {
    const base::I32 lo = base::iota_i32(b);
    return {lo, lo + base::set1_i32(base::kLanes)};   // wrapping lane add, as the API's iota
}
// Lane i = b + float(i) with one rounding: base::kLanes + float(j) is an exact small integer.
PIXLIT_SIMD_INLINE F32 iota_f32(float b) {
    return {base::iota_f32(b), base::set1_f32(b) + base::iota_f32(static_cast<float>(base::kLanes))};
}
PIXLIT_SIMD_INLINE M32 mask_true() { return {base::mask_true(), base::mask_true()}; }
PIXLIT_SIMD_INLINE M32 mask_false() { return {base::mask_false(), base::mask_false()}; }
PIXLIT_SIMD_INLINE M32 mask_first_n(int n) {
    const int k = detail::clamp_lanes(n);
    return {base::mask_first_n(k), base::mask_first_n(k - base::kLanes)};
}
// The base backends read only their kLanes low bits.
PIXLIT_SIMD_INLINE M32 mask_from_bits(unsigned bits) {
    return {base::mask_from_bits(bits), base::mask_from_bits(bits >> base::kLanes)};
}

// ---- F32 arithmetic ----
PIXLIT_SIMD_INLINE F32 operator+(F32 a, F32 b) { return {a.lo + b.lo, a.hi + b.hi}; }
PIXLIT_SIMD_INLINE F32 operator-(F32 a, F32 b) { return {a.lo - b.lo, a.hi - b.hi}; }
PIXLIT_SIMD_INLINE F32 operator*(F32 a, F32 b) { return {a.lo * b.lo, a.hi * b.hi}; }
PIXLIT_SIMD_INLINE F32 operator/(F32 a, F32 b) { return {a.lo / b.lo, a.hi / b.hi}; }
PIXLIT_SIMD_INLINE F32 min(F32 a, F32 b) { return {base::min(a.lo, b.lo), base::min(a.hi, b.hi)}; }
PIXLIT_SIMD_INLINE F32 max(F32 a, F32 b) { return {base::max(a.lo, b.lo), base::max(a.hi, b.hi)}; }
PIXLIT_SIMD_INLINE F32 abs(F32 a) { return {base::abs(a.lo), base::abs(a.hi)}; }
PIXLIT_SIMD_INLINE F32 neg(F32 a) { return {base::neg(a.lo), base::neg(a.hi)}; }
PIXLIT_SIMD_INLINE F32 operator-(F32 a) { return neg(a); }
PIXLIT_SIMD_INLINE F32 sqrt(F32 a) { return {base::sqrt(a.lo), base::sqrt(a.hi)}; }
PIXLIT_SIMD_INLINE F32 floor(F32 a) { return {base::floor(a.lo), base::floor(a.hi)}; }
PIXLIT_SIMD_INLINE F32 ceil(F32 a) { return {base::ceil(a.lo), base::ceil(a.hi)}; }

// ---- comparisons ----
PIXLIT_SIMD_INLINE M32 operator==(F32 a, F32 b) { return {a.lo == b.lo, a.hi == b.hi}; }
PIXLIT_SIMD_INLINE M32 operator!=(F32 a, F32 b) { return {a.lo != b.lo, a.hi != b.hi}; }
PIXLIT_SIMD_INLINE M32 operator<(F32 a, F32 b) { return {a.lo < b.lo, a.hi < b.hi}; }
PIXLIT_SIMD_INLINE M32 operator<=(F32 a, F32 b) { return {a.lo <= b.lo, a.hi <= b.hi}; }
PIXLIT_SIMD_INLINE M32 operator>(F32 a, F32 b) { return {a.lo > b.lo, a.hi > b.hi}; }
PIXLIT_SIMD_INLINE M32 operator>=(F32 a, F32 b) { return {a.lo >= b.lo, a.hi >= b.hi}; }
PIXLIT_SIMD_INLINE M32 operator==(I32 a, I32 b) { return {a.lo == b.lo, a.hi == b.hi}; }
PIXLIT_SIMD_INLINE M32 operator!=(I32 a, I32 b) { return {a.lo != b.lo, a.hi != b.hi}; }
PIXLIT_SIMD_INLINE M32 operator<(I32 a, I32 b) { return {a.lo < b.lo, a.hi < b.hi}; }
PIXLIT_SIMD_INLINE M32 operator<=(I32 a, I32 b) { return {a.lo <= b.lo, a.hi <= b.hi}; }
PIXLIT_SIMD_INLINE M32 operator>(I32 a, I32 b) { return {a.lo > b.lo, a.hi > b.hi}; }
PIXLIT_SIMD_INLINE M32 operator>=(I32 a, I32 b) { return {a.lo >= b.lo, a.hi >= b.hi}; }

// ---- I32 arithmetic ----
PIXLIT_SIMD_INLINE I32 operator+(I32 a, I32 b) { return {a.lo + b.lo, a.hi + b.hi}; }
PIXLIT_SIMD_INLINE I32 operator-(I32 a, I32 b) { return {a.lo - b.lo, a.hi - b.hi}; }
PIXLIT_SIMD_INLINE I32 operator-(I32 a) { return {-a.lo, -a.hi}; }
PIXLIT_SIMD_INLINE I32 mullo(I32 a, I32 b) { return {base::mullo(a.lo, b.lo), base::mullo(a.hi, b.hi)}; }
PIXLIT_SIMD_INLINE I32 min(I32 a, I32 b) { return {base::min(a.lo, b.lo), base::min(a.hi, b.hi)}; }
PIXLIT_SIMD_INLINE I32 max(I32 a, I32 b) { return {base::max(a.lo, b.lo), base::max(a.hi, b.hi)}; }
PIXLIT_SIMD_INLINE I32 abs(I32 a) { return {base::abs(a.lo), base::abs(a.hi)}; }

// ---- bitwise ----
PIXLIT_SIMD_INLINE I32 operator&(I32 a, I32 b) { return {a.lo & b.lo, a.hi & b.hi}; }
PIXLIT_SIMD_INLINE I32 operator|(I32 a, I32 b) { return {a.lo | b.lo, a.hi | b.hi}; }
PIXLIT_SIMD_INLINE I32 operator^(I32 a, I32 b) { return {a.lo ^ b.lo, a.hi ^ b.hi}; }
PIXLIT_SIMD_INLINE I32 operator~(I32 a) { return {~a.lo, ~a.hi}; }
PIXLIT_SIMD_INLINE I32 andnot(I32 a, I32 b) { return {base::andnot(a.lo, b.lo), base::andnot(a.hi, b.hi)}; }
PIXLIT_SIMD_INLINE M32 operator&(M32 a, M32 b) { return {a.lo & b.lo, a.hi & b.hi}; }
PIXLIT_SIMD_INLINE M32 operator|(M32 a, M32 b) { return {a.lo | b.lo, a.hi | b.hi}; }
PIXLIT_SIMD_INLINE M32 operator^(M32 a, M32 b) { return {a.lo ^ b.lo, a.hi ^ b.hi}; }
PIXLIT_SIMD_INLINE M32 operator~(M32 a) { return {~a.lo, ~a.hi}; }
PIXLIT_SIMD_INLINE M32 andnot(M32 a, M32 b) { return {base::andnot(a.lo, b.lo), base::andnot(a.hi, b.hi)}; }
PIXLIT_SIMD_INLINE I16 operator&(I16 a, I16 b) { return {a.lo & b.lo, a.hi & b.hi}; }
PIXLIT_SIMD_INLINE I16 operator|(I16 a, I16 b) { return {a.lo | b.lo, a.hi | b.hi}; }
PIXLIT_SIMD_INLINE I16 operator^(I16 a, I16 b) { return {a.lo ^ b.lo, a.hi ^ b.hi}; }
PIXLIT_SIMD_INLINE I16 operator~(I16 a) { return {~a.lo, ~a.hi}; }
PIXLIT_SIMD_INLINE I16 andnot(I16 a, I16 b) { return {base::andnot(a.lo, b.lo), base::andnot(a.hi, b.hi)}; }

// ---- shifts by immediate (the base checks N) ----
template <int N>
PIXLIT_SIMD_INLINE I32 sll(I32 a) { return {base::sll<N>(a.lo), base::sll<N>(a.hi)}; }
template <int N>
PIXLIT_SIMD_INLINE I32 srl(I32 a) { return {base::srl<N>(a.lo), base::srl<N>(a.hi)}; }
template <int N>
PIXLIT_SIMD_INLINE I32 sra(I32 a) { return {base::sra<N>(a.lo), base::sra<N>(a.hi)}; }
template <int N>
PIXLIT_SIMD_INLINE I16 sll(I16 a) { return {base::sll<N>(a.lo), base::sll<N>(a.hi)}; }
template <int N>
PIXLIT_SIMD_INLINE I16 srl(I16 a) { return {base::srl<N>(a.lo), base::srl<N>(a.hi)}; }
template <int N>
PIXLIT_SIMD_INLINE I16 sra(I16 a) { return {base::sra<N>(a.lo), base::sra<N>(a.hi)}; }

// ---- conversions and bit casts (per half: memory order is kept) ----
PIXLIT_SIMD_INLINE F32 to_f32(I32 a) { return {base::to_f32(a.lo), base::to_f32(a.hi)}; }
PIXLIT_SIMD_INLINE I32 trunc_i32(F32 a) { return {base::trunc_i32(a.lo), base::trunc_i32(a.hi)}; }
PIXLIT_SIMD_INLINE I32 round_i32(F32 a) { return {base::round_i32(a.lo), base::round_i32(a.hi)}; }
PIXLIT_SIMD_INLINE I32 as_i32(F32 a) { return {base::as_i32(a.lo), base::as_i32(a.hi)}; }
PIXLIT_SIMD_INLINE F32 as_f32(I32 a) { return {base::as_f32(a.lo), base::as_f32(a.hi)}; }
PIXLIT_SIMD_INLINE I32 as_i32(M32 a) { return {base::as_i32(a.lo), base::as_i32(a.hi)}; }
PIXLIT_SIMD_INLINE I16 as_i16(I32 a) { return {base::as_i16(a.lo), base::as_i16(a.hi)}; }
PIXLIT_SIMD_INLINE I32 as_i32(I16 a) { return {base::as_i32(a.lo), base::as_i32(a.hi)}; }

// ---- masks ----
PIXLIT_SIMD_INLINE F32 select(M32 m, F32 a, F32 b) { return {base::select(m.lo, a.lo, b.lo), base::select(m.hi, a.hi, b.hi)}; }
PIXLIT_SIMD_INLINE I32 select(M32 m, I32 a, I32 b) { return {base::select(m.lo, a.lo, b.lo), base::select(m.hi, a.hi, b.hi)}; }
PIXLIT_SIMD_INLINE unsigned movemask(M32 m) { return base::movemask(m.lo) | (base::movemask(m.hi) << base::kLanes); }
PIXLIT_SIMD_INLINE bool any(M32 m) { return base::any(m.lo | m.hi); }
PIXLIT_SIMD_INLINE bool all(M32 m) { return base::all(m.lo & m.hi); }
PIXLIT_SIMD_INLINE bool none(M32 m) { return base::none(m.lo | m.hi); }

// ---- I16 ----
PIXLIT_SIMD_INLINE I16 operator+(I16 a, I16 b) { return {a.lo + b.lo, a.hi + b.hi}; }
PIXLIT_SIMD_INLINE I16 operator-(I16 a, I16 b) { return {a.lo - b.lo, a.hi - b.hi}; }
PIXLIT_SIMD_INLINE I16 adds(I16 a, I16 b) { return {base::adds(a.lo, b.lo), base::adds(a.hi, b.hi)}; }
PIXLIT_SIMD_INLINE I16 subs(I16 a, I16 b) { return {base::subs(a.lo, b.lo), base::subs(a.hi, b.hi)}; }
PIXLIT_SIMD_INLINE I16 min(I16 a, I16 b) { return {base::min(a.lo, b.lo), base::min(a.hi, b.hi)}; }
PIXLIT_SIMD_INLINE I16 max(I16 a, I16 b) { return {base::max(a.lo, b.lo), base::max(a.hi, b.hi)}; }
PIXLIT_SIMD_INLINE I16 mullo(I16 a, I16 b) { return {base::mullo(a.lo, b.lo), base::mullo(a.hi, b.hi)}; }
PIXLIT_SIMD_INLINE I16 mulhi(I16 a, I16 b) { return {base::mulhi(a.lo, b.lo), base::mulhi(a.hi, b.hi)}; }
PIXLIT_SIMD_INLINE I16 mulhrs(I16 a, I16 b) { return {base::mulhrs(a.lo, b.lo), base::mulhrs(a.hi, b.hi)}; }
PIXLIT_SIMD_INLINE I16 abs(I16 a) { return {base::abs(a.lo), base::abs(a.hi)}; }
// I16 lanes [0, kLanes) are exactly the lo half's vector: the exchange is free.
PIXLIT_SIMD_INLINE I16 swap_halves(I16 a) { return {a.hi, a.lo}; }

// ---- packing ----
// pack_i16: lanes a[0..kLanes) fill the lo half (a.lo then a.hi), b's the hi half.
PIXLIT_SIMD_INLINE I16 pack_i16(I32 a, I32 b) { return {base::pack_i16(a.lo, a.hi), base::pack_i16(b.lo, b.hi)}; }
PIXLIT_SIMD_INLINE I32 widen_lo(I16 a) { return {base::widen_lo(a.lo), base::widen_hi(a.lo)}; }
PIXLIT_SIMD_INLINE I32 widen_hi(I16 a) { return {base::widen_lo(a.hi), base::widen_hi(a.hi)}; }
PIXLIT_SIMD_INLINE I32 pack_u8(I16 a, I16 b) { return {base::pack_u8(a.lo, a.hi), base::pack_u8(b.lo, b.hi)}; }
PIXLIT_SIMD_INLINE I16 unpack_u8_lo(I32 a) { return {base::unpack_u8_lo(a.lo), base::unpack_u8_hi(a.lo)}; }
PIXLIT_SIMD_INLINE I16 unpack_u8_hi(I32 a) { return {base::unpack_u8_lo(a.hi), base::unpack_u8_hi(a.hi)}; }

// ---- gather ----
PIXLIT_SIMD_INLINE I32 gather_i32(const std::int32_t* p, I32 index) {
    return {base::gather_i32(p, index.lo), base::gather_i32(p, index.hi)};
}
PIXLIT_SIMD_INLINE F32 gather_f32(const float* p, I32 index) {
    return {base::gather_f32(p, index.lo), base::gather_f32(p, index.hi)};
}
PIXLIT_SIMD_INLINE I32 gather_i32(const std::int32_t* p, I32 index, M32 m) {
    return {base::gather_i32(p, index.lo, m.lo), base::gather_i32(p, index.hi, m.hi)};
}
PIXLIT_SIMD_INLINE F32 gather_f32(const float* p, I32 index, M32 m) {
    return {base::gather_f32(p, index.lo, m.lo), base::gather_f32(p, index.hi, m.hi)};
}
PIXLIT_SIMD_INLINE I32 gather_u8x4(const std::uint8_t* p, I32 offset) {
    return {base::gather_u8x4(p, offset.lo), base::gather_u8x4(p, offset.hi)};
}

}  // inline namespace PIXLIT_SIMD_TU_NS
