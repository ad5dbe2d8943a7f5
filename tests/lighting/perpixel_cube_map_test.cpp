#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "perpixel_test_util.h"
#include "pixlit/lighting/cube_map.h"

namespace cube = pixlit::lighting::cube;

namespace {

constexpr double kPi = 3.14159265358979323846;

double angle_deg(const double a[3], const double b[3]) {
    double d = 0, la = 0, lb = 0;
    for (int k = 0; k < 3; ++k) {
        d += a[k] * b[k];
        la += a[k] * a[k];
        lb += b[k] * b[k];
    }
    // atan2 form: accurate for tiny angles, unlike acos.
    const double cx = a[1] * b[2] - a[2] * b[1], cy = a[2] * b[0] - a[0] * b[2],
                 cz = a[0] * b[1] - a[1] * b[0];
    (void)la;
    (void)lb;
    return std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), d) * 180.0 / kPi;
}

double lookup_error(const cube::CubeMapView& m, cube::Filter f, const double d[3]) {
    std::uint8_t rgb[3];
    const float x = static_cast<float>(d[0]), y = static_cast<float>(d[1]), z = static_cast<float>(d[2]);
    if (f == cube::Filter::nearest)
        cube::lookup_nearest(m, x, y, z, rgb);
    else
        cube::lookup_bilinear(m, x, y, z, rgb);
    const double got[3] = {static_cast<double>(cube::decode(rgb[0])),
                           static_cast<double>(cube::decode(rgb[1])),
                           static_cast<double>(cube::decode(rgb[2]))};
    return angle_deg(got, d);
}

}  // namespace

TEST_CASE("cube map: face selection follows the GL table for every face") {
    struct Case { float r[3]; cube::Face face; float s, t; };
    // s = (sc/|ma| + 1)/2, t = (tc/|ma| + 1)/2 with (sc, tc) from GL's table.
    const Case cases[] = {
        {{2.0f, 1.0f, -0.5f}, cube::Face::pos_x, (0.25f + 1) / 2, (-0.5f + 1) / 2},   // -rz, -ry
        {{-2.0f, 1.0f, -0.5f}, cube::Face::neg_x, (-0.25f + 1) / 2, (-0.5f + 1) / 2}, // +rz, -ry
        {{1.0f, 2.0f, -0.5f}, cube::Face::pos_y, (0.5f + 1) / 2, (-0.25f + 1) / 2},   // +rx, +rz
        {{1.0f, -2.0f, -0.5f}, cube::Face::neg_y, (0.5f + 1) / 2, (0.25f + 1) / 2},   // +rx, -rz
        {{1.0f, -0.5f, 2.0f}, cube::Face::pos_z, (0.5f + 1) / 2, (0.25f + 1) / 2},    // +rx, -ry
        {{1.0f, -0.5f, -2.0f}, cube::Face::neg_z, (-0.5f + 1) / 2, (0.25f + 1) / 2},  // -rx, -ry
    };
    for (const Case& c : cases) {
        const cube::FaceCoord fc = cube::select_face(c.r[0], c.r[1], c.r[2]);
        CHECK(fc.face == c.face);
        CHECK(fc.s == doctest::Approx(c.s).epsilon(1e-6));
        CHECK(fc.t == doctest::Approx(c.t).epsilon(1e-6));
    }
    // Ties go to x, then y.
    CHECK(cube::select_face(1, 1, 1).face == cube::Face::pos_x);
    CHECK(cube::select_face(0, -1, 1).face == cube::Face::neg_y);
    // Degenerate input: +X centre, no NaN escapes.
    const cube::FaceCoord z = cube::select_face(0, 0, 0);
    CHECK(z.face == cube::Face::pos_x);
    CHECK(z.s == 0.5f);
    const cube::FaceCoord nan = cube::select_face(std::nanf(""), 0, 0);
    CHECK(nan.s == 0.5f);
}

TEST_CASE("cube map: face_direction inverts select_face (seeded 1e5)") {
    pixlit_test::Rng rng(5);
    for (int i = 0; i < 100000; ++i) {
        const float r[3] = {static_cast<float>(rng.range(-1, 1)), static_cast<float>(rng.range(-1, 1)),
                            static_cast<float>(rng.range(-1, 1))};
        const cube::FaceCoord fc = cube::select_face(r[0], r[1], r[2]);
        REQUIRE(fc.s >= 0.0f);
        REQUIRE(fc.s <= 1.0f);
        REQUIRE(fc.t >= 0.0f);
        REQUIRE(fc.t <= 1.0f);
        float d[3];
        cube::face_direction(fc.face, fc.s, fc.t, d);
        const double a[3] = {r[0], r[1], r[2]}, b[3] = {d[0], d[1], d[2]};
        REQUIRE(angle_deg(a, b) < 1e-3);
    }
}

TEST_CASE("cube map: generation rejects bad arguments without writing") {
    std::vector<std::uint8_t> buf(cube::cube_map_bytes(8) + 1, 0xAB);
    cube::CubeMapView v;
    CHECK(cube::generate_normalization_cube_map(nullptr, buf.size(), 8, &v) == pixlit::Status::null_pointer);
    CHECK(cube::generate_normalization_cube_map(buf.data(), buf.size(), 8, nullptr) == pixlit::Status::null_pointer);
    CHECK(cube::generate_normalization_cube_map(buf.data(), buf.size(), 7, &v) == pixlit::Status::invalid_size);
    CHECK(cube::generate_normalization_cube_map(buf.data(), buf.size(), 257, &v) == pixlit::Status::invalid_size);
    CHECK(cube::generate_normalization_cube_map(buf.data(), cube::cube_map_bytes(8) - 1, 8, &v) ==
          pixlit::Status::buffer_too_small);
    for (std::uint8_t b : buf) REQUIRE(b == 0xAB);
    CHECK(cube::generate_normalization_cube_map(buf.data(), buf.size(), 8, &v) == pixlit::Status::ok);
    CHECK(buf.back() == 0xAB);   // guard byte after the map untouched
    CHECK(v.face_size == 8);
}

TEST_CASE("cube map: max angular error per face size and filter, incl. edges and corners") {
    std::vector<std::uint8_t> buf(cube::cube_map_bytes(cube::kMaxFaceSize));
    // 2.2 million directions per face size and filter natively. Emulated hosted targets run an
    // eighth (275,000): the lookups are the same IEEE float code on every target, so the host
    // run finds the maximum and the target run checks that its own build stays within it.
#if defined(PIXLIT_TEST_EMULATED) && !PIXLIT_BARE_METAL
    constexpr std::uint32_t kDiv = 8;
#else
    constexpr std::uint32_t kDiv = pixlit_test::kScaleDiv;
#endif
    const int n_random = static_cast<int>(2000000u / kDiv);
    const int n_edge = static_cast<int>(200000u / kDiv);
    for (int li = 0; li < 6; ++li) {
        const std::int32_t size = 8 << li;
        cube::CubeMapView m;
        REQUIRE(cube::generate_normalization_cube_map(buf.data(), buf.size(), size, &m) == pixlit::Status::ok);
        for (int fi = 0; fi < 2; ++fi) {
            const auto filter = fi ? cube::Filter::bilinear : cube::Filter::nearest;
            pixlit_test::Rng rng(1000u + static_cast<unsigned>(li * 2 + fi));
            double worst = 0;
            for (int i = 0; i < n_random; ++i) {   // uniform on the sphere
                const double z = rng.range(-1, 1), phi = rng.range(0, 2 * kPi);
                const double r = std::sqrt(1 - z * z);
                const double d[3] = {r * std::cos(phi), r * std::sin(phi), z};
                worst = std::fmax(worst, lookup_error(m, filter, d));
            }
            for (int i = 0; i < n_edge; ++i) {   // on and next to the 12 edges: two equal major axes
                const double a = rng.range(-1, 1);
                const double eps = rng.range(-1e-3, 1e-3);
                const double sx = (i & 1) ? 1 : -1, sy = (i & 2) ? 1 : -1;
                const int axis = (i >> 2) % 3;
                double d[3];
                d[axis] = a;
                d[(axis + 1) % 3] = sx;
                d[(axis + 2) % 3] = sy * (1 + eps);
                worst = std::fmax(worst, lookup_error(m, filter, d));
            }
            for (int c = 0; c < 8; ++c) {   // the 8 corners, exactly and slightly off
                for (int k = 0; k < 27; ++k) {
                    const double e[3] = {1e-4 * (k % 3 - 1), 1e-4 * ((k / 3) % 3 - 1), 1e-4 * (k / 9 - 1)};
                    const double d[3] = {((c & 1) ? 1 : -1) + e[0], ((c & 2) ? 1 : -1) + e[1],
                                         ((c & 4) ? 1 : -1) + e[2]};
                    worst = std::fmax(worst, lookup_error(m, filter, d));
                }
            }
            MESSAGE("cube map N=" << size << std::string(fi ? " bilinear" : " nearest") << ": max angle "
                                  << worst << " deg");
            CHECK(worst <= static_cast<double>(cube::kCubeMapMaxAngleDeg[li][fi]));
        }
    }
}
