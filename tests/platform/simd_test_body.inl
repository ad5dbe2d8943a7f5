// One body for every lane backend: included inside pixlit::test::lanes::<isa> with
// `namespace simd = pixlit::simd::<isa>;` in a TU compiled for that ISA. It only moves raw
// words in and out of lane operations; the checks live in simd_test.cpp.
// Inputs that an op needs beyond a and b: masks are c < 0 (or a < 0 for the mask ops),
// counts are c[0] % (kLanes + 3) - 1 (so -1 .. kLanes + 1), gather indices c & 63.

inline simd::I32 li(const std::uint32_t* p) { return simd::load_bytes(p); }
inline simd::F32 lf(const std::uint32_t* p) { return simd::as_f32(simd::load_bytes(p)); }
inline simd::I16 lh(const std::uint32_t* p) { return simd::as_i16(simd::load_bytes(p)); }
inline void si(std::uint32_t* p, simd::I32 v) { simd::store_bytes(p, v); }
inline void sf(std::uint32_t* p, simd::F32 v) { simd::store_bytes(p, simd::as_i32(v)); }
inline void sh(std::uint32_t* p, simd::I16 v) { simd::store_bytes(p, simd::as_i32(v)); }
inline void sm(std::uint32_t* p, simd::M32 m) { simd::store_bytes(p, simd::as_i32(m)); }
inline simd::M32 neg_mask(const std::uint32_t* p) { return li(p) < simd::set1_i32(0); }
inline int count_of(const std::uint32_t* c) {
    return static_cast<int>(c[0] % static_cast<std::uint32_t>(simd::kLanes + 3)) - 1;
}
inline float word_f32(std::uint32_t w) {
    float f;
    std::memcpy(&f, &w, sizeof f);
    return f;
}
inline std::int32_t word_i32(std::uint32_t w) {
    std::int32_t i;
    std::memcpy(&i, &w, sizeof i);
    return i;
}
inline void fill(std::uint32_t* out, std::uint32_t w) {
    for (int i = 0; i < simd::kLanes; ++i) out[i] = w;
}

inline void run_one(Op op, const std::uint32_t* a, const std::uint32_t* b, const std::uint32_t* c,
                    const std::int32_t* table, const float* table_f, std::uint32_t* out) {
    constexpr int N = simd::kLanes;
    const simd::I32 index = li(c) & simd::set1_i32(kGatherTableSize - 1);
    switch (op) {
        case Op::load_store_f32: {
            float x[N], y[N];
            std::memcpy(x, a, sizeof x);
            simd::store(y, simd::load_f32(x));
            std::memcpy(out, y, sizeof y);
            break;
        }
        case Op::load_store_bytes: si(out, li(a)); break;
        case Op::set1_f32: sf(out, simd::set1_f32(word_f32(a[0]))); break;
        case Op::set1_i32: si(out, simd::set1_i32(word_i32(a[0]))); break;
        case Op::set1_i16: {
            std::int16_t h;
            std::memcpy(&h, a, sizeof h);
            sh(out, simd::set1_i16(h));
            break;
        }
        case Op::iota_i32: si(out, simd::iota_i32(word_i32(a[0]))); break;
        case Op::iota_f32: sf(out, simd::iota_f32(word_f32(a[0]))); break;
        case Op::mask_true: sm(out, simd::mask_true()); break;
        case Op::mask_false: sm(out, simd::mask_false()); break;
        case Op::mask_first_n: sm(out, simd::mask_first_n(count_of(c))); break;
        case Op::mask_from_bits: sm(out, simd::mask_from_bits(a[0])); break;
        case Op::load_partial_f32: {
            float x[N], y[N];
            std::memcpy(x, a, sizeof x);
            simd::store(y, simd::load_partial_f32(x, count_of(c)));
            std::memcpy(out, y, sizeof y);
            break;
        }
        case Op::load_partial_i32: {
            std::int32_t x[N];
            std::memcpy(x, a, sizeof x);
            si(out, simd::load_partial_i32(x, count_of(c)));
            break;
        }
        case Op::store_partial_f32: {
            float y[N];
            std::uint32_t s = kSentinel;
            for (float& e : y) std::memcpy(&e, &s, sizeof e);
            simd::store_partial(y, lf(a), count_of(c));
            std::memcpy(out, y, sizeof y);
            break;
        }
        case Op::store_partial_i32: {
            std::int32_t y[N];
            for (std::int32_t& e : y) e = word_i32(kSentinel);
            simd::store_partial(y, li(a), count_of(c));
            std::memcpy(out, y, sizeof y);
            break;
        }
        case Op::store_masked_f32: {
            float y[N];
            std::uint32_t s = kSentinel;
            for (float& e : y) std::memcpy(&e, &s, sizeof e);
            simd::store_masked(y, neg_mask(c), lf(a));
            std::memcpy(out, y, sizeof y);
            break;
        }
        case Op::store_masked_i32: {
            std::int32_t y[N];
            for (std::int32_t& e : y) e = word_i32(kSentinel);
            simd::store_masked(y, neg_mask(c), li(a));
            std::memcpy(out, y, sizeof y);
            break;
        }
        case Op::load_u8: {
            std::uint8_t x[N];
            std::memcpy(x, a, sizeof x);
            si(out, simd::load_u8(x));
            break;
        }
        case Op::load_u16: {
            std::uint16_t x[N];
            std::memcpy(x, a, sizeof x);
            si(out, simd::load_u16(x));
            break;
        }
        case Op::store_u8: {
            fill(out, kSentinel);
            std::uint8_t y[N];
            std::memcpy(y, out, sizeof y);
            simd::store_u8(y, li(a));
            std::memcpy(out, y, sizeof y);
            break;
        }
        case Op::store_u16: {
            fill(out, kSentinel);
            std::uint16_t y[N];
            std::memcpy(y, out, sizeof y);
            simd::store_u16(y, li(a));
            std::memcpy(out, y, sizeof y);
            break;
        }
        case Op::add_f32: sf(out, lf(a) + lf(b)); break;
        case Op::sub_f32: sf(out, lf(a) - lf(b)); break;
        case Op::mul_f32: sf(out, lf(a) * lf(b)); break;
        case Op::div_f32: sf(out, lf(a) / lf(b)); break;
        case Op::min_f32: sf(out, simd::min(lf(a), lf(b))); break;
        case Op::max_f32: sf(out, simd::max(lf(a), lf(b))); break;
        case Op::abs_f32: sf(out, simd::abs(lf(a))); break;
        case Op::neg_f32: sf(out, simd::neg(lf(a))); break;
        case Op::unary_minus_f32: sf(out, -lf(a)); break;
        case Op::sqrt_f32: sf(out, simd::sqrt(lf(a))); break;
        case Op::floor_f32: sf(out, simd::floor(lf(a))); break;
        case Op::ceil_f32: sf(out, simd::ceil(lf(a))); break;
        case Op::eq_f32: sm(out, lf(a) == lf(b)); break;
        case Op::ne_f32: sm(out, lf(a) != lf(b)); break;
        case Op::lt_f32: sm(out, lf(a) < lf(b)); break;
        case Op::le_f32: sm(out, lf(a) <= lf(b)); break;
        case Op::gt_f32: sm(out, lf(a) > lf(b)); break;
        case Op::ge_f32: sm(out, lf(a) >= lf(b)); break;
        case Op::select_f32: sf(out, simd::select(neg_mask(c), lf(a), lf(b))); break;
        case Op::to_f32: sf(out, simd::to_f32(li(a))); break;
        case Op::trunc_i32: si(out, simd::trunc_i32(lf(a))); break;
        case Op::round_i32: si(out, simd::round_i32(lf(a))); break;
        case Op::bitcast_roundtrip: si(out, simd::as_i32(simd::as_f32(li(a))) ^ simd::as_i32(simd::as_i16(li(b)))); break;
        case Op::as_i16_add: si(out, simd::as_i32(simd::as_i16(li(a)) + simd::as_i16(li(b)))); break;
        case Op::add_i32: si(out, li(a) + li(b)); break;
        case Op::sub_i32: si(out, li(a) - li(b)); break;
        case Op::neg_i32: si(out, -li(a)); break;
        case Op::mullo_i32: si(out, simd::mullo(li(a), li(b))); break;
        case Op::min_i32: si(out, simd::min(li(a), li(b))); break;
        case Op::max_i32: si(out, simd::max(li(a), li(b))); break;
        case Op::abs_i32: si(out, simd::abs(li(a))); break;
        case Op::and_i32: si(out, li(a) & li(b)); break;
        case Op::or_i32: si(out, li(a) | li(b)); break;
        case Op::xor_i32: si(out, li(a) ^ li(b)); break;
        case Op::not_i32: si(out, ~li(a)); break;
        case Op::andnot_i32: si(out, simd::andnot(li(a), li(b))); break;
        case Op::sll0_i32: si(out, simd::sll<0>(li(a))); break;
        case Op::sll1_i32: si(out, simd::sll<1>(li(a))); break;
        case Op::sll13_i32: si(out, simd::sll<13>(li(a))); break;
        case Op::sll31_i32: si(out, simd::sll<31>(li(a))); break;
        case Op::srl0_i32: si(out, simd::srl<0>(li(a))); break;
        case Op::srl1_i32: si(out, simd::srl<1>(li(a))); break;
        case Op::srl13_i32: si(out, simd::srl<13>(li(a))); break;
        case Op::srl31_i32: si(out, simd::srl<31>(li(a))); break;
        case Op::sra0_i32: si(out, simd::sra<0>(li(a))); break;
        case Op::sra1_i32: si(out, simd::sra<1>(li(a))); break;
        case Op::sra13_i32: si(out, simd::sra<13>(li(a))); break;
        case Op::sra31_i32: si(out, simd::sra<31>(li(a))); break;
        case Op::eq_i32: sm(out, li(a) == li(b)); break;
        case Op::ne_i32: sm(out, li(a) != li(b)); break;
        case Op::lt_i32: sm(out, li(a) < li(b)); break;
        case Op::le_i32: sm(out, li(a) <= li(b)); break;
        case Op::gt_i32: sm(out, li(a) > li(b)); break;
        case Op::ge_i32: sm(out, li(a) >= li(b)); break;
        case Op::select_i32: si(out, simd::select(neg_mask(c), li(a), li(b))); break;
        case Op::mask_and: sm(out, neg_mask(a) & neg_mask(b)); break;
        case Op::mask_or: sm(out, neg_mask(a) | neg_mask(b)); break;
        case Op::mask_xor: sm(out, neg_mask(a) ^ neg_mask(b)); break;
        case Op::mask_not: sm(out, ~neg_mask(a)); break;
        case Op::mask_andnot: sm(out, simd::andnot(neg_mask(a), neg_mask(b))); break;
        // Mask sources that make all-set and all-clear vectors common.
        case Op::movemask: fill(out, 0); out[0] = simd::movemask(neg_mask(a)); break;
        case Op::any: fill(out, 0); out[0] = simd::any((li(a) & simd::set1_i32(7)) == simd::set1_i32(0)) ? 1u : 0u; break;
        case Op::all: fill(out, 0); out[0] = simd::all((li(a) & simd::set1_i32(7)) != simd::set1_i32(0)) ? 1u : 0u; break;
        case Op::none: fill(out, 0); out[0] = simd::none((li(a) & simd::set1_i32(7)) == simd::set1_i32(0)) ? 1u : 0u; break;
        case Op::add_i16: sh(out, lh(a) + lh(b)); break;
        case Op::sub_i16: sh(out, lh(a) - lh(b)); break;
        case Op::adds_i16: sh(out, simd::adds(lh(a), lh(b))); break;
        case Op::subs_i16: sh(out, simd::subs(lh(a), lh(b))); break;
        case Op::min_i16: sh(out, simd::min(lh(a), lh(b))); break;
        case Op::max_i16: sh(out, simd::max(lh(a), lh(b))); break;
        case Op::mullo_i16: sh(out, simd::mullo(lh(a), lh(b))); break;
        case Op::mulhi_i16: sh(out, simd::mulhi(lh(a), lh(b))); break;
        case Op::mulhrs_i16: sh(out, simd::mulhrs(lh(a), lh(b))); break;
        case Op::abs_i16: sh(out, simd::abs(lh(a))); break;
        case Op::swap_halves: sh(out, simd::swap_halves(lh(a))); break;
        case Op::and_i16: sh(out, lh(a) & lh(b)); break;
        case Op::or_i16: sh(out, lh(a) | lh(b)); break;
        case Op::xor_i16: sh(out, lh(a) ^ lh(b)); break;
        case Op::not_i16: sh(out, ~lh(a)); break;
        case Op::andnot_i16: sh(out, simd::andnot(lh(a), lh(b))); break;
        case Op::sll0_i16: sh(out, simd::sll<0>(lh(a))); break;
        case Op::sll1_i16: sh(out, simd::sll<1>(lh(a))); break;
        case Op::sll7_i16: sh(out, simd::sll<7>(lh(a))); break;
        case Op::sll15_i16: sh(out, simd::sll<15>(lh(a))); break;
        case Op::srl0_i16: sh(out, simd::srl<0>(lh(a))); break;
        case Op::srl1_i16: sh(out, simd::srl<1>(lh(a))); break;
        case Op::srl7_i16: sh(out, simd::srl<7>(lh(a))); break;
        case Op::srl15_i16: sh(out, simd::srl<15>(lh(a))); break;
        case Op::sra0_i16: sh(out, simd::sra<0>(lh(a))); break;
        case Op::sra1_i16: sh(out, simd::sra<1>(lh(a))); break;
        case Op::sra7_i16: sh(out, simd::sra<7>(lh(a))); break;
        case Op::sra15_i16: sh(out, simd::sra<15>(lh(a))); break;
        case Op::pack_i16: sh(out, simd::pack_i16(li(a), li(b))); break;
        case Op::widen_lo: si(out, simd::widen_lo(lh(a))); break;
        case Op::widen_hi: si(out, simd::widen_hi(lh(a))); break;
        case Op::pack_u8: si(out, simd::pack_u8(lh(a), lh(b))); break;
        case Op::unpack_u8_lo: sh(out, simd::unpack_u8_lo(li(a))); break;
        case Op::unpack_u8_hi: sh(out, simd::unpack_u8_hi(li(a))); break;
        case Op::gather_i32: si(out, simd::gather_i32(table, index)); break;
        case Op::gather_f32: sf(out, simd::gather_f32(table_f, index)); break;
        case Op::gather_i32_masked: si(out, simd::gather_i32(table, index, neg_mask(b))); break;
        case Op::gather_f32_masked: sf(out, simd::gather_f32(table_f, index, neg_mask(b))); break;
        case Op::gather_u8x4:
            si(out, simd::gather_u8x4(reinterpret_cast<const std::uint8_t*>(table),
                                      simd::min(li(c) & simd::set1_i32(255), simd::set1_i32(252))));
            break;
        case Op::count: break;
    }
}

inline void run_ops(Op op, const std::uint32_t* a, const std::uint32_t* b, const std::uint32_t* c,
                    const std::int32_t* table, std::uint32_t* out, int vectors) {
    float table_f[kGatherTableSize];
    std::memcpy(table_f, table, sizeof table_f);
    const std::size_t n = static_cast<std::size_t>(simd::kLanes);
    for (int v = 0; v < vectors; ++v) {
        const std::size_t off = static_cast<std::size_t>(v) * n;
        run_one(op, a + off, b + off, c + off, table, table_f, out + off);
    }
}
