#include "pixlit/lighting/gl_fixed.h"

#include <cmath>
#include <cstdint>
#include <limits>

namespace pixlit::gl {

namespace {

using i64 = std::int64_t;
using u64 = std::uint64_t;

constexpr i64 kOne30 = i64(1) << 30;
constexpr i64 kOne24 = i64(1) << 24;

// floor(v / 2^s + 1/2) for s >= 1 without shifting a negative value (implementation-defined
// before C++20): computed on the magnitude, so ties round away from zero for v < 0 and toward
// +inf for v > 0; either way |error| <= 1/2 unit.
constexpr i64 shr_round(i64 v, int s) noexcept {
    const i64 half = i64(1) << (s - 1);
    return v >= 0 ? (v + half) >> s : -((-v + half - 1) >> s);
}

constexpr i64 div_round(i64 num, i64 den) noexcept {  // den > 0
    return num >= 0 ? (num + den / 2) / den : -((-num + den / 2) / den);
}

// floor(sqrt(x)), bit by bit (no divide, no float).
std::uint32_t isqrt64(u64 x) noexcept {
    u64 r = 0;
    u64 bit = u64(1) << 62;
    while (bit > x) bit >>= 2;
    while (bit != 0) {
        if (x >= r + bit) {
            x -= r + bit;
            r = (r >> 1) + bit;
        } else {
            r >>= 1;
        }
        bit >>= 2;
    }
    return static_cast<std::uint32_t>(r);
}

i64 iabs(i64 v) noexcept { return v < 0 ? -v : v; }

// Index of the highest set bit of v > 0 (0..62).
int high_bit(u64 v) noexcept {
#if defined(__GNUC__) || defined(__clang__)
    return 63 - __builtin_clzll(v);
#else
    int b = 0;
    while (v >>= 1) ++b;
    return b;
#endif
}

// Unit vector of d (any scale, |d_i| < 2^62) in Q2_30, and |d| in d's own units as
// length_raw * 2^-shift (shift may be negative). The vector is first scaled by a power of two
// so that its largest component is in [2^29, 2^30): then |d|^2 < 3 * 2^60 fits u64, the square
// root has >= 29 significant bits and each component's relative error is below 2^-28.
struct Normalized {
    std::int32_t u[3] = {0, 0, 0};
    i64 length = 0;  // Q(shift)
    int shift = 0;
};

Normalized normalize3(i64 d0, i64 d1, i64 d2) noexcept {
    Normalized r;
    i64 m = iabs(d0);
    if (iabs(d1) > m) m = iabs(d1);
    if (iabs(d2) > m) m = iabs(d2);
    if (m == 0) return r;
    const int k = 29 - high_bit(static_cast<u64>(m));  // m * 2^k in [2^29, 2^30)
    i64 e[3] = {d0, d1, d2};
    for (i64& x : e) x = k >= 0 ? x * (i64(1) << k) : shr_round(x, -k);
    const u64 sq = static_cast<u64>(e[0] * e[0]) + static_cast<u64>(e[1] * e[1]) + static_cast<u64>(e[2] * e[2]);
    const i64 len = static_cast<i64>(isqrt64(sq));  // [2^29, 2^31)
    // One division: rcp = 2^61 / len in (2^30, 2^32], relative error <= 2^-31; then
    // u_i = e_i * rcp / 2^31 with |e_i * rcp| < 2^62.
    const i64 rcp = div_round(i64(1) << 61, len);
    for (int i = 0; i < 3; ++i) r.u[i] = static_cast<std::int32_t>(shr_round(e[i] * rcp, 31));
    r.length = len;
    r.shift = k;
    return r;
}

i64 dot30(const std::int32_t a[3], const std::int32_t b[3]) noexcept {
    return shr_round(i64(a[0]) * b[0] + i64(a[1]) * b[1] + i64(a[2]) * b[2], 30);
}

// ---- x^e = exp2(e log2 x) ----------------------------------------------------------------
// Tables made at compile time by series that converge to double precision on their ranges.
constexpr double kLn2 = 0.69314718055994530942;

constexpr double cx_ln_1_2(double x) {  // x in [1, 2]: ln x = 2 atanh((x - 1)/(x + 1)), z <= 1/3
    const double z = (x - 1.0) / (x + 1.0);
    const double z2 = z * z;
    double term = z, sum = 0.0;
    for (int k = 0; k < 30; ++k) {
        sum += term / (2 * k + 1);
        term *= z2;
    }
    return 2.0 * sum;
}

constexpr double cx_exp_small(double x) {  // |x| <= ln 2: Taylor, 30 terms
    double term = 1.0, sum = 1.0;
    for (int k = 1; k < 30; ++k) {
        term *= x / k;
        sum += term;
    }
    return sum;
}

constexpr int kPowTableBits = 8;
constexpr int kPowTableSize = (1 << kPowTableBits) + 1;

struct PowTables {
    std::uint32_t log2[kPowTableSize];  // log2(1 + j/256), Q.30
    std::uint32_t exp2[kPowTableSize];  // 2^(j/256), Q.30 (values in [2^30, 2^31])
};

constexpr PowTables make_pow_tables() {
    PowTables t{};
    for (int j = 0; j < kPowTableSize; ++j) {
        const double f = static_cast<double>(j) / (kPowTableSize - 1);
        t.log2[j] = static_cast<std::uint32_t>(cx_ln_1_2(1.0 + f) / kLn2 * 1073741824.0 + 0.5);
        t.exp2[j] = static_cast<std::uint32_t>(cx_exp_small(f * kLn2) * 1073741824.0 + 0.5);
    }
    return t;
}

}  // namespace

FxUnit fixed_power(FxUnit x_in, UQ8_24 e_in) noexcept {
    static constexpr PowTables kTab = make_pow_tables();
    static_assert(kTab.log2[kPowTableSize - 1] == (1u << 30), "log2(2) = 1");
    static_assert(kTab.exp2[0] == (1u << 30) && kTab.exp2[kPowTableSize - 1] == (1u << 31), "2^0, 2^1");
    const std::uint32_t e = e_in.raw;
    const i64 x = x_in.raw;
    if (e == 0) return FxUnit::from_raw(static_cast<std::int32_t>(kOne30));  // 0^0 = 1
    if (x <= 0) return FxUnit::from_raw(0);
    if (x >= kOne30) return FxUnit::from_raw(static_cast<std::int32_t>(kOne30));
    // x = 2^(p - 30) * m, m in [1, 2): m as 30 fraction bits.
    const int p = high_bit(static_cast<u64>(x));  // x < 2^30 here
    const u64 m = static_cast<u64>(x) << (30 - p);  // [2^30, 2^31)
    const u64 t = m - (u64(1) << 30);
    const std::uint32_t idx = static_cast<std::uint32_t>(t >> (30 - kPowTableBits));
    const u64 fr = t & ((u64(1) << (30 - kPowTableBits)) - 1);
    const i64 l0 = kTab.log2[idx], l1 = kTab.log2[idx + 1];
    const i64 log2m = l0 + shr_round((l1 - l0) * static_cast<i64>(fr), 30 - kPowTableBits);
    const i64 log2x_24 = shr_round(i64(p - 30) * (i64(1) << 30) + log2m, 6);  // Q.24, in [-30, 0]
    const i64 y = shr_round(log2x_24 * static_cast<i64>(e), 24);    // Q.24, <= 0
    if (y < -30 * kOne24) return FxUnit::from_raw(0);                // below 2^-30
    const i64 ny = -y;
    const i64 ipart = (ny + kOne24 - 1) >> 24;  // ceil(-y): y = -ipart + f, f in [0, 1)
    const i64 f = y + ipart * kOne24;           // Q.24
    const std::uint32_t fi = static_cast<std::uint32_t>(f >> (24 - kPowTableBits));
    const i64 ffr = f & ((i64(1) << (24 - kPowTableBits)) - 1);
    const i64 e0 = kTab.exp2[fi], e1 = kTab.exp2[fi + 1];
    const i64 ex = e0 + shr_round((e1 - e0) * ffr, 24 - kPowTableBits);  // Q.30 in [1, 2]
    const i64 r = ipart == 0 ? ex : shr_round(ex, static_cast<int>(ipart));
    return FxUnit::from_raw(static_cast<std::int32_t>(r > kOne30 ? kOne30 : r));
}

Status prepare_fixed(const PreparedLighting<double>& p, PreparedLightingFixed* out) noexcept {
    if (out == nullptr) return Status::null_pointer;
    if (p.color_material.enabled) return Status::invalid_value;
    bool ok = true;
    const auto position = [&](double v) {
        if (!(std::fabs(v) < kMaxFixedCoordinate)) ok = false;
        return FxPosition::from_double(v).raw;
    };
    const auto unit = [&](double v) {
        if (!(std::fabs(v) <= 1.0)) ok = false;
        return FxUnit::from_double(v).raw;
    };
    const auto color = [&](double v) {
        if (!(std::fabs(v) < kMaxFixedColorProduct)) ok = false;
        return Q8_24::from_double(v).raw;
    };
    const auto exponent = [&](double v) { return UQ8_24::from_double(v).raw; };
    PreparedLightingFixed f;
    f.count = p.count;
    for (int face = 0; face < 2; ++face) {
        for (int c = 0; c < 3; ++c) f.base[face][c] = color(p.base[face][c]);
        f.alpha[face] = color(glm::clamp(p.alpha[face], 0.0, 1.0));
        f.shininess[face] = exponent(p.shininess[face]);
    }
    for (int i = 0; i < p.count; ++i) {
        const PreparedLight<double>& L = p.light[i];
        FixedLight& F = f.light[i];
        F.positional = L.positional;
        F.spot = L.spot;
        F.attenuated = L.attenuated;
        for (int c = 0; c < 3; ++c) {
            F.position[c] = L.positional ? position(L.position[c]) : unit(L.position[c]);
            F.spot_direction[c] = unit(L.spot_direction[c]);
            for (int face = 0; face < 2; ++face) {
                F.ambient_product[face][c] = color(L.ambient_product[face][c]);
                F.diffuse_product[face][c] = color(L.diffuse_product[face][c]);
                F.specular_product[face][c] = color(L.specular_product[face][c]);
            }
        }
        F.cos_cutoff = unit(L.cos_cutoff);
        F.spot_exponent = exponent(L.spot_exponent);
        F.k0 = position(L.k0);
        F.k1 = position(L.k1);
        F.k2 = position(L.k2);
    }
    for (int c = 0; c < 3; ++c) {
        f.eye_direction[c] = unit(p.eye_direction[c]);
        f.eye_position[c] = position(p.eye_position[c]);
    }
    f.distance_scale = position(p.distance_scale);
    f.local_viewer = p.local_viewer;
    f.separate_specular = p.separate_specular;
    if (!ok) return Status::invalid_value;
    *out = f;
    return Status::ok;
}

LitColor8 light_vertex_fixed(const PreparedLightingFixed& p, const FxPosition v_in[3], const FxUnit n_in[3],
                             bool back) noexcept {
    const int face = back ? 1 : 0;
    const std::int32_t v[3] = {v_in[0].raw, v_in[1].raw, v_in[2].raw};
    std::int32_t n[3] = {n_in[0].raw, n_in[1].raw, n_in[2].raw};
    if (back)
        for (std::int32_t& c : n) c = -c;
    i64 pri[3] = {p.base[face][0], p.base[face][1], p.base[face][2]};  // Q8_24
    i64 sec[3] = {0, 0, 0};
    std::int32_t vp_eye[3];
    if (p.local_viewer) {
        const Normalized e = normalize3(i64(p.eye_position[0]) - v[0], i64(p.eye_position[1]) - v[1],
                                        i64(p.eye_position[2]) - v[2]);
        for (int c = 0; c < 3; ++c) vp_eye[c] = e.u[c];
    } else {
        for (int c = 0; c < 3; ++c) vp_eye[c] = p.eye_direction[c];
    }
    const UQ8_24 shininess = UQ8_24::from_raw(p.shininess[face]);
    for (int i = 0; i < p.count; ++i) {
        const FixedLight& L = p.light[i];
        std::int32_t vp[3];
        i64 att = kOne24;  // Q8_24
        if (L.positional) {
            const Normalized d = normalize3(i64(L.position[0]) - v[0], i64(L.position[1]) - v[1],
                                            i64(L.position[2]) - v[2]);
            for (int c = 0; c < 3; ++c) vp[c] = d.u[c];
            if (L.attenuated) {
                // Eye-space distance in Q16_16: (length * 2^-shift) * distance_scale.
                const i64 dist_obj = d.shift > 0 ? shr_round(d.length, d.shift) : d.length * (i64(1) << -d.shift);
                const i64 dist = shr_round(dist_obj * p.distance_scale, 16);
                const i64 d2 = shr_round(dist * dist, 16);
                i64 denom = L.k0 + shr_round(L.k1 * dist, 16);
                const i64 cap = i64(1) << 46;  // att below 2^-22: saturating keeps it ~0
                denom += (L.k2 != 0 && d2 > cap / L.k2) ? cap : shr_round(L.k2 * d2, 16);
                // Q8_24 = 2^40 / Q16_16; att * spot saturates at the format's 128.
                att = denom <= (i64(1) << 9) ? (i64(1) << 31) - 1 : div_round(i64(1) << 40, denom);
            }
        } else {
            for (int c = 0; c < 3; ++c) vp[c] = L.position[c];
        }
        if (L.spot) {
            const std::int32_t to_v[3] = {-vp[0], -vp[1], -vp[2]};
            const i64 sd = dot30(to_v, L.spot_direction);
            if (sd < L.cos_cutoff) continue;
            const i64 spot = fixed_power(FxUnit::from_raw(static_cast<std::int32_t>(sd)),
                                         UQ8_24::from_raw(L.spot_exponent)).raw;
            att = shr_round(att * spot, 30);
        }
        const i64 n_dot_vp = dot30(n, vp);
        i64 term[3] = {L.ambient_product[face][0], L.ambient_product[face][1], L.ambient_product[face][2]};
        if (n_dot_vp > 0) {
            for (int c = 0; c < 3; ++c) term[c] += shr_round(n_dot_vp * L.diffuse_product[face][c], 30);
            const Normalized h = normalize3(i64(vp[0]) + vp_eye[0], i64(vp[1]) + vp_eye[1], i64(vp[2]) + vp_eye[2]);
            i64 n_dot_h = dot30(n, h.u);
            if (n_dot_h > kOne30) n_dot_h = kOne30;
            if (n_dot_h < 0) n_dot_h = 0;
            const i64 power = fixed_power(FxUnit::from_raw(static_cast<std::int32_t>(n_dot_h)), shininess).raw;
            const i64 att_power = shr_round(att * power, 30);  // Q8_24
            for (int c = 0; c < 3; ++c) sec[c] += shr_round(att_power * L.specular_product[face][c], 24);
        }
        for (int c = 0; c < 3; ++c) pri[c] += shr_round(att * term[c], 24);
    }
    const auto to8 = [](i64 q24) {
        if (q24 <= 0) return Unorm8::from_raw(0);
        if (q24 >= kOne24) return Unorm8::from_raw(255);
        return Unorm8::from_raw(static_cast<std::uint8_t>((q24 * 255 + (kOne24 >> 1)) >> 24));
    };
    LitColor8 r;
    if (!p.separate_specular)
        for (int c = 0; c < 3; ++c) {
            pri[c] += sec[c];
            sec[c] = 0;
        }
    for (int c = 0; c < 3; ++c) {
        r.primary[c] = to8(pri[c]);
        r.secondary[c] = to8(sec[c]);
    }
    r.primary[3] = to8(p.alpha[face]);
    r.secondary[3] = Unorm8::from_raw(0);
    return r;
}

}  // namespace pixlit::gl
