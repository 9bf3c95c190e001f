// The contact model of docs/PHYSICS.md (LAMMPS pair_style granular:
//   hertz/material E damp nu damping coeff_restitution tangential mindlin NULL 1.0 mu),
// every formula in one place. Particle-particle and particle-wall contacts both call
// `hertz_mindlin`; a wall is a body of the same material with infinite radius and mass
// (R* = R_i, m* = m_i), so only the effective radius, mass and torque arm differ: they enter
// through ContactConstants (R* = R/2, m* = m/2 for two equal spheres; R* = R, m* = m at a wall).
#pragma once
#include <cmath>

namespace silo::sim {

// Material constants shared by every contact of a scene (one material).
struct ContactMaterial {
  double kn_coeff = 0;   // (4/3) E*            -> k_n a is the normal stiffness
  double kt_coeff = 0;   // 8 G*                -> k_t = 8 G* a
  double eta0 = 0;       // damping prefactor for coeff_restitution
  double friction = 0;   // mu
};

// E* = [(1-nu_i^2)/E_i + (1-nu_j^2)/E_j]^-1, here with i and j of the same material.
inline double effective_youngs_modulus(double E, double nu) { return 1.0 / (2.0 * (1.0 - nu * nu) / E); }

// G* = [2(2-nu_i)(1+nu_i)/E_i + 2(2-nu_j)(1+nu_j)/E_j]^-1, same material.
inline double effective_shear_modulus(double E, double nu) {
  return 1.0 / (4.0 * (2.0 - nu) * (1.0 + nu) / E);
}

// eta0 = sqrt(5) (-ln e) / sqrt(pi^2 + ln^2 e)   (0.293195 for e = 0.66)
inline double damping_prefactor(double restitution) {
  const double l = std::log(restitution);
  return std::sqrt(5.0) * (-l) / std::sqrt(M_PI * M_PI + l * l);
}

inline ContactMaterial make_material(double E, double nu, double restitution, double mu) {
  ContactMaterial m;
  m.kn_coeff = 4.0 / 3.0 * effective_youngs_modulus(E, nu);
  m.kt_coeff = 8.0 * effective_shear_modulus(E, nu);
  m.eta0 = damping_prefactor(restitution);
  m.friction = mu;
  return m;
}

// The constants of one kind of contact (particle-particle, or particle-wall), with the scene's
// effective radius R* and mass m* folded in. With s = sqrt(delta) and a = sqrt(R* delta):
//   k_n a         = (4/3) E* sqrt(R*) s                 = kn_sqrt_reff * s
//   eta_n         = eta0 sqrt(m* k_n a)                 = eta_coeff * sqrt(s)
//   k_t = 8 G* a  = 8 G* sqrt(R*) s                     = kt_sqrt_reff * s
// The scenes are monodisperse, so each kind has one set, computed once per scene.
struct ContactConstants {
  double kn_sqrt_reff = 0;   // (4/3) E* sqrt(R*)
  double eta_coeff = 0;      // eta0 sqrt(m* (4/3) E* sqrt(R*))
  double kt_sqrt_reff = 0;   // 8 G* sqrt(R*)
  double friction = 0;       // mu
};

inline ContactConstants make_contact_constants(const ContactMaterial& m, double reff, double meff) {
  ContactConstants c;
  c.kn_sqrt_reff = m.kn_coeff * std::sqrt(reff);
  c.eta_coeff = m.eta0 * std::sqrt(meff * c.kn_sqrt_reff);
  c.kt_sqrt_reff = m.kt_coeff * std::sqrt(reff);
  c.friction = m.friction;
  return c;
}

// Geometry and kinematics of one contact, as seen from body i.
template <class T>
struct ContactInputT {
  T nx, ny, nz;        // unit normal from j (or the wall) to i
  T delta;             // overlap, > 0
  T vrx, vry, vrz;     // v_i - v_j (or v_i - v_wall)
  T wrx, wry, wrz;     // R_i w_i + R_j w_j (or R_i w_i for a wall)
  T hx = 0, hy = 0, hz = 0;  // tangential history xi before the step, m
};

// Result: force on i (j gets the opposite) and n x F_t, from which each torque follows:
// tau_i = -arm_i (n x F_t), with arm_i = R_i - delta/2 for a pair and R_i for a wall.
template <class T>
struct ContactOutputT {
  T fx, fy, fz;
  T cx, cy, cz;        // n x F_t
  T fn;                // signed normal force magnitude F_n (elastic + damping)
  T hx, hy, hz;        // tangential history xi after the step, m
};

using ContactInput = ContactInputT<double>;
using ContactOutput = ContactOutputT<double>;

// The constants in the working precision T of a kernel (float for model.precision = mixed).
template <class T>
struct ContactConstantsT {
  T kn_sqrt_reff, eta_coeff, kt_sqrt_reff, friction;
  explicit ContactConstantsT(const ContactConstants& k)
      : kn_sqrt_reff(static_cast<T>(k.kn_sqrt_reff)), eta_coeff(static_cast<T>(k.eta_coeff)),
        kt_sqrt_reff(static_cast<T>(k.kt_sqrt_reff)), friction(static_cast<T>(k.friction)) {}
};

// The normal terms of a contact of overlap delta, shared by every form of the law below:
//   s = sqrt(delta),  a = sqrt(R* delta),  F_ne = k_n a delta = kn_sqrt_reff s delta (k_n = (4/3) E*),
//   eta_n = eta0 sqrt(m* k_n a) = eta_coeff sqrt(s)
template <class T>
struct HertzNormalTerms {
  T s, fne, eta_n;
};
template <class T, class K>
[[gnu::always_inline]] inline HertzNormalTerms<T> hertz_normal_terms(const K& k, T delta) {
  const T s = std::sqrt(delta);
  const T kna = k.kn_sqrt_reff * s;
  return {s, kna * delta, k.eta_coeff * std::sqrt(s)};
}

// One Hertz-Mindlin contact step; the tangential history xi goes in with the input (c.h*) and
// comes out with the result (out.h*). Values in and out, no pointers: loops over many contacts
// (`omp simd`) then keep everything in vector registers.
template <class T, class K>
[[gnu::always_inline]] inline ContactOutputT<T> hertz_mindlin_t(const K& k, const ContactInputT<T>& c, T dt) {
  const auto [s, fne, eta_n] = hertz_normal_terms<T>(k, c.delta);
  // F_n = F_ne - eta_n v_n
  const T vn = c.vrx * c.nx + c.vry * c.ny + c.vrz * c.nz;
  const T fn = fne - eta_n * vn;

  // v_t = v_r - (v_r . n) n - (R_i w_i + R_j w_j) x n
  const T vtx = c.vrx - vn * c.nx - (c.wry * c.nz - c.wrz * c.ny);
  const T vty = c.vry - vn * c.ny - (c.wrz * c.nx - c.wrx * c.nz);
  const T vtz = c.vrz - vn * c.nz - (c.wrx * c.ny - c.wry * c.nx);

  // Written without branches (each "if" below is a select), so that loops over many contacts
  // vectorise; a lane that does not take a branch computes it anyway and discards the result.
  // 1. if xi . n != 0: rotate xi into the current tangent plane, keeping its length
  //    (xi' = xi - (xi . n) n, scaled by |xi| / |xi'|; zero when xi' = 0)
  const T hx0 = c.hx, hy0 = c.hy, hz0 = c.hz;
  const T hn = hx0 * c.nx + hy0 * c.ny + hz0 * c.nz;
  const T len2 = hx0 * hx0 + hy0 * hy0 + hz0 * hz0;
  const T px = hx0 - hn * c.nx, py = hy0 - hn * c.ny, pz = hz0 - hn * c.nz;
  const T plen2 = px * px + py * py + pz * pz;
  const T rscale = plen2 > T(0) ? std::sqrt(len2 / plen2) : T(0);
  const bool rotate = hn != T(0);
  // 2. xi += v_t dt
  T hx = (rotate ? px * rscale : hx0) + vtx * dt;
  T hy = (rotate ? py * rscale : hy0) + vty * dt;
  T hz = (rotate ? pz * rscale : hz0) + vtz * dt;
  // 3. F_t = -k_t xi - eta_t v_t,  k_t = 8 G* a,  eta_t = 1.0 * eta_n
  const T kt = k.kt_sqrt_reff * s;
  const T eta_t = eta_n;
  T ftx = -kt * hx - eta_t * vtx;
  T fty = -kt * hy - eta_t * vty;
  T ftz = -kt * hz - eta_t * vtz;
  // 4. Coulomb: if |F_t| > mu |F_n|: F_t scaled to F_scrit = mu |F_n|, xi = -(F_t + eta_t v_t)/k_t
  const T fscrit = k.friction * std::fabs(fn);
  const T ft2 = ftx * ftx + fty * fty + ftz * ftz;
  const bool slip = ft2 > fscrit * fscrit;
  const T sc = fscrit / std::sqrt(ft2);
  const T sftx = ftx * sc, sfty = fty * sc, sftz = ftz * sc;
  const T inv_kt = T(1) / kt;
  hx = slip ? -(sftx + eta_t * vtx) * inv_kt : hx;
  hy = slip ? -(sfty + eta_t * vty) * inv_kt : hy;
  hz = slip ? -(sftz + eta_t * vtz) * inv_kt : hz;
  ftx = slip ? sftx : ftx;
  fty = slip ? sfty : fty;
  ftz = slip ? sftz : ftz;
  ContactOutputT<T> out;
  out.hx = hx;
  out.hy = hy;
  out.hz = hz;
  out.fx = fn * c.nx + ftx;
  out.fy = fn * c.ny + fty;
  out.fz = fn * c.nz + ftz;
  // n x F_t
  out.cx = c.ny * ftz - c.nz * fty;
  out.cy = c.nz * ftx - c.nx * ftz;
  out.cz = c.nx * fty - c.ny * ftx;
  out.fn = fn;
  return out;
}

// The same step for a flat wall whose normal is n = +e_z (the front wall; the back wall by the
// mirror image z -> -z, see depth_wall_forces), with the terms that n's zero components cancel
// left out: v_n = v_rz, v_t = (v_rx - w_ry, v_ry + w_rx, 0), xi . n = xi_z, F_n along z, and
// n x F_t = (-F_ty, F_tx, 0). Each remaining operation is the one hertz_mindlin_t does, in the
// same order, so the results agree with it bit for bit (up to the sign of a zero;
// contact_model_test checks this).
template <class T, class K>
[[gnu::always_inline]] inline ContactOutputT<T> hertz_mindlin_flat_t(const K& k, const ContactInputT<T>& c, T dt) {
  const auto [s, fne, eta_n] = hertz_normal_terms<T>(k, c.delta);
  const T vn = c.vrz;
  const T fn = fne - eta_n * vn;
  const T vtx = c.vrx - c.wry;
  const T vty = c.vry + c.wrx;
  // 1. rotate xi into the tangent plane (xi' = (xi_x, xi_y, 0)), keeping its length
  const T hn = c.hz;
  const T len2 = c.hx * c.hx + c.hy * c.hy + c.hz * c.hz;
  const T plen2 = c.hx * c.hx + c.hy * c.hy;
  const T rscale = plen2 > T(0) ? std::sqrt(len2 / plen2) : T(0);
  const bool rotate = hn != T(0);
  // 2. xi += v_t dt
  T hx = (rotate ? c.hx * rscale : c.hx) + vtx * dt;
  T hy = (rotate ? c.hy * rscale : c.hy) + vty * dt;
  // 3. F_t = -k_t xi - eta_t v_t
  const T kt = k.kt_sqrt_reff * s;
  const T eta_t = eta_n;
  T ftx = -kt * hx - eta_t * vtx;
  T fty = -kt * hy - eta_t * vty;
  // 4. Coulomb
  const T fscrit = k.friction * std::fabs(fn);
  const T ft2 = ftx * ftx + fty * fty;
  const bool slip = ft2 > fscrit * fscrit;
  const T sc = fscrit / std::sqrt(ft2);
  const T sftx = ftx * sc, sfty = fty * sc;
  const T inv_kt = T(1) / kt;
  hx = slip ? -(sftx + eta_t * vtx) * inv_kt : hx;
  hy = slip ? -(sfty + eta_t * vty) * inv_kt : hy;
  ftx = slip ? sftx : ftx;
  fty = slip ? sfty : fty;
  ContactOutputT<T> out;
  out.hx = hx;
  out.hy = hy;
  out.hz = T(0);
  out.fx = ftx;
  out.fy = fty;
  out.fz = fn;
  out.cx = -fty;
  out.cy = ftx;
  out.cz = T(0);
  out.fn = fn;
  return out;
}

// The double-precision step (the reference model).
[[gnu::always_inline]] inline ContactOutput hertz_mindlin(const ContactConstants& k, const ContactInput& c, double dt) {
  return hertz_mindlin_t<double>(k, c, dt);
}

// The same, with the history h[3] updated in place (for single contacts and tests).
inline ContactOutput hertz_mindlin(const ContactConstants& k, ContactInput c, double dt, double* h) {
  c.hx = h[0];
  c.hy = h[1];
  c.hz = h[2];
  const ContactOutput o = hertz_mindlin(k, c, dt);
  h[0] = o.hx;
  h[1] = o.hy;
  h[2] = o.hz;
  return o;
}

}  // namespace silo::sim
