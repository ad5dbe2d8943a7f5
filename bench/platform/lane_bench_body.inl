// Included inside pixlit::bench::lanes::<isa> with `namespace simd = pixlit::simd::<isa>;`.
inline void float_math(const Arrays& a) {
    const simd::F32 one = simd::set1_f32(1.0f), lo = simd::set1_f32(-4.0f), hi = simd::set1_f32(4.0f);
    for (int i = 0; i < a.count; i += simd::kLanes) {
        const simd::F32 x = simd::load_f32(a.x + i), y = simd::load_f32(a.y + i);
        const simd::F32 r = simd::sqrt(x * x + y * y) / (simd::abs(x) + one);
        simd::store(a.out_f + i, simd::min(simd::max(simd::floor(r * hi), lo), hi));
    }
}
inline void q15_math(const Arrays& a) {
    for (int i = 0; i < 2 * a.count; i += 2 * simd::kLanes) {
        const simd::I16 p = simd::load_i16(a.p + i), q = simd::load_i16(a.q + i);
        simd::store(a.out_h + i, simd::sra<1>(simd::adds(simd::mulhrs(p, q), p)));
    }
}
inline void gather(const Arrays& a) {
    const simd::I32 three = simd::set1_i32(3);
    for (int i = 0; i < a.count; i += simd::kLanes) {
        const simd::I32 ix = simd::load_i32(a.index + i);
        simd::store(a.out_i + i, simd::gather_i32(a.table, ix) + simd::mullo(ix, three));
    }
}
inline void pack_rgba(const Arrays& a) {
    // Four float channels per output pixel group: 4 * kLanes floats -> 4 * kLanes bytes.
    const simd::F32 scale = simd::set1_f32(255.0f);
    const int step = 4 * simd::kLanes;
    for (int i = 0; i + step <= a.count; i += step) {
        const simd::I32 c0 = simd::round_i32(simd::load_f32(a.x + i) * scale);
        const simd::I32 c1 = simd::round_i32(simd::load_f32(a.x + i + simd::kLanes) * scale);
        const simd::I32 c2 = simd::round_i32(simd::load_f32(a.x + i + 2 * simd::kLanes) * scale);
        const simd::I32 c3 = simd::round_i32(simd::load_f32(a.x + i + 3 * simd::kLanes) * scale);
        simd::store_bytes(a.out_i + i / 4, simd::pack_u8(simd::pack_i16(c0, c1), simd::pack_i16(c2, c3)));
    }
}
