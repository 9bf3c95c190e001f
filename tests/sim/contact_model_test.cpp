// The contact model against its closed forms (docs/PHYSICS.md, "Contact model").
#include <gtest/gtest.h>

#include "sim/contact_model.h"

namespace silo::sim {
namespace {

constexpr double kNu = 2.0 / 7.0;

TEST(ContactModel, EffectiveModuliForPoissonTwoSevenths) {
  // E* = E / (2 (1 - nu^2)) = E / (2 * 45/49) = 49/90 E;  k_n = (4/3) E* = 98/135 E = 0.725926 E.
  // G* = E / (4 (2 - nu)(1 + nu)) = E / (4 * 12/7 * 9/7) = 49/432 E;  8 G* = 49/54 E = 0.907407 E.
  const double E = 1e5;
  EXPECT_NEAR(effective_youngs_modulus(E, kNu), 49.0 / 90.0 * E, 1e-9 * E);
  EXPECT_NEAR(effective_shear_modulus(E, kNu), 49.0 / 432.0 * E, 1e-9 * E);
  const ContactMaterial m = make_material(E, kNu, 0.66, 0.5);
  EXPECT_NEAR(m.kn_coeff / E, 0.7259, 5e-5);   // PHYSICS.md reference figure
  EXPECT_NEAR(m.kt_coeff / E, 0.9074, 5e-5);
}

TEST(ContactModel, DampingPrefactorForRestitution066) {
  // eta0 = sqrt(5)(-ln 0.66)/sqrt(pi^2 + ln^2 0.66); ln 0.66 = -0.415515:
  // sqrt(5) * 0.415515 = 0.929120; sqrt(9.869604 + 0.172653) = 3.168952; eta0 = 0.293195.
  EXPECT_NEAR(damping_prefactor(0.66), 0.293195, 1e-6);
  EXPECT_EQ(damping_prefactor(1.0), 0.0);
}

// Hertz normal force with damping at several overlaps, along n = (0, 1, 0), no tangential motion:
// F_n = k_n sqrt(R* delta) delta - eta0 sqrt(m* k_n sqrt(R* delta)) v_n.
TEST(ContactModel, HertzForceAndDampingMatchClosedForm) {
  const double E = 1e5;
  const ContactMaterial mat = make_material(E, kNu, 0.66, 0.5);
  const double reff = 0.25, meff = M_PI / 12.0, vn = -0.3;  // approaching
  for (double delta : {1e-4, 1e-3, 1e-2, 5e-2}) {
    ContactInput c{0, 1, 0, delta, 0, vn, 0, 0, 0, 0};
    double h[3] = {0, 0, 0};
    const ContactOutput o = hertz_mindlin(make_contact_constants(mat, reff, meff), c, 1e-4, h);
    const double kn = 98.0 / 135.0 * E;
    const double a = std::sqrt(reff * delta);
    const double expected = kn * a * delta - 0.293195 * std::sqrt(meff * kn * a) * vn;
    EXPECT_NEAR(o.fy, expected, 1e-5 * std::fabs(expected)) << "delta " << delta;
    EXPECT_NEAR(o.fx, 0.0, 1e-12);
    EXPECT_NEAR(o.fz, 0.0, 1e-12);
  }
}

// Tangential spring: one step of sliding velocity v_t builds xi = v_t dt and F_t = -k_t xi - eta_t v_t
// while below the Coulomb limit; a large history saturates at |F_t| = mu |F_n| and xi is rescaled
// so that -k_t xi - eta_t v_t = F_t.
TEST(ContactModel, MindlinSpringAndCoulombLimit) {
  const double E = 1e5, mu = 0.5, delta = 1e-2, reff = 0.5, meff = M_PI / 6.0, dt = 1e-4;
  const ContactMaterial mat = make_material(E, kNu, 0.66, mu);
  const double a = std::sqrt(reff * delta), kt = 49.0 / 54.0 * E * a;
  const double kna = 98.0 / 135.0 * E * a, eta = damping_prefactor(0.66) * std::sqrt(meff * kna);
  // Small tangential velocity along x: elastic regime.
  {
    ContactInput c{0, 1, 0, delta, 1e-3, 0, 0, 0, 0, 0};
    double h[3] = {0, 0, 0};
    const ContactOutput o = hertz_mindlin(make_contact_constants(mat, reff, meff), c, dt, h);
    EXPECT_NEAR(h[0], 1e-3 * dt, 1e-15);
    EXPECT_NEAR(o.fx, -kt * 1e-3 * dt - eta * 1e-3, 1e-9);
  }
  // Large history: saturated.
  {
    ContactInput c{0, 1, 0, delta, 0.5, 0, 0, 0, 0, 0};
    double h[3] = {0.1, 0, 0};
    const ContactOutput o = hertz_mindlin(make_contact_constants(mat, reff, meff), c, dt, h);
    const double fn = kna * delta;
    EXPECT_NEAR(std::hypot(o.fx, o.fz), mu * fn, 1e-9 * fn);
    EXPECT_LT(o.fx, 0.0);  // opposes the sliding
    EXPECT_NEAR(-kt * h[0] - eta * 0.5, o.fx, 1e-9 * fn);
  }
}

// The history is rotated into the tangent plane with its length kept.
TEST(ContactModel, HistoryRotatedIntoTangentPlaneKeepsLength) {
  const ContactMaterial mat = make_material(1e5, kNu, 0.66, 10.0);
  const double n = 1.0 / std::sqrt(2.0);
  ContactInput c{n, n, 0, 1e-3, 0, 0, 0, 0, 0, 0};
  double h[3] = {1e-4, 0, 0};  // has a normal component: xi . n = 0.7071e-4
  hertz_mindlin(make_contact_constants(mat, 0.25, 0.26), c, 1e-4, h);
  EXPECT_NEAR(h[0] * n + h[1] * n, 0.0, 1e-18);
  EXPECT_NEAR(std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]), 1e-4, 1e-15);
}

}  // namespace
}  // namespace silo::sim

namespace silo::sim {
namespace {

// The flat-wall form (n = +e_z, the terms n's zero components cancel left out) gives the general
// law's forces, torques and history, bit for bit, on random contacts that stick and that slip,
// with and without a history to rotate; and the back wall (n = -e_z) is its mirror image.
template <class T>
void check_flat_wall_matches_general(std::uint64_t seed) {
  const ContactMaterial mat = make_material(1e5, 2.0 / 7.0, 0.66, 0.5);
  const ContactConstantsT<T> k(make_contact_constants(mat, 0.5, 0.52));
  std::uint64_t st = seed;
  auto uniform = [&](double a, double b) {  // SplitMix64
    st += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = st;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<T>(a + (b - a) * static_cast<double>(z >> 11) * 0x1.0p-53);
  };
  int slipped = 0, rotated = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    ContactInputT<T> c{T(0), T(0), T(1), uniform(1e-6, 1e-2), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1),
                       uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1e-3, 1e-3), uniform(-1e-3, 1e-3),
                       trial % 3 == 0 ? T(0) : uniform(-1e-4, 1e-4)};
    const T dt = T(1e-4);
    const ContactOutputT<T> g = hertz_mindlin_t<T>(k, c, dt), f = hertz_mindlin_flat_t<T>(k, c, dt);
    slipped += g.fx * g.fx + g.fy * g.fy > T(0.999) * (T(0.25) * g.fn * g.fn);
    rotated += c.hz != T(0);
    for (auto [a, b] : {std::pair{g.fx, f.fx}, {g.fy, f.fy}, {g.fz, f.fz}, {g.cx, f.cx}, {g.cy, f.cy},
                        {g.hx, f.hx}, {g.hy, f.hy}, {g.fn, f.fn}})
      ASSERT_EQ(a, b) << "trial " << trial;
    EXPECT_EQ(g.cz, T(0));
    EXPECT_EQ(g.hz, T(0));
    // The back wall: n = -e_z, the same contact mirrored (v_z, w_x, w_y, xi_z flipped).
    ContactInputT<T> m = c;
    m.nz = T(-1);
    m.vrz = -c.vrz;
    m.wrx = -c.wrx;
    m.wry = -c.wry;
    m.hz = -c.hz;
    const ContactOutputT<T> b = hertz_mindlin_t<T>(k, m, dt);
    ASSERT_EQ(b.fx, f.fx);
    ASSERT_EQ(b.fy, f.fy);
    ASSERT_EQ(b.fz, -f.fz);
    ASSERT_EQ(b.cx, -f.cx);
    ASSERT_EQ(b.cy, -f.cy);
    ASSERT_EQ(b.hx, f.hx);
    ASSERT_EQ(b.hy, f.hy);
  }
  EXPECT_GT(slipped, 100);
  EXPECT_GT(rotated, 1000);
}

TEST(ContactModel, FlatWallFormMatchesTheGeneralLawDouble) { check_flat_wall_matches_general<double>(1); }
TEST(ContactModel, FlatWallFormMatchesTheGeneralLawFloat) { check_flat_wall_matches_general<float>(2); }

}  // namespace
}  // namespace silo::sim
