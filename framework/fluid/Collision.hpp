#pragma once
// Two-relaxation-time collision with Guo forcing and, in cells covered by
// solids, the partially saturated solid term; for one cell (T = double) or a
// pack of cells side by side in x (T = Pack).
//
// With f_q^+- = (f_q +- f_qbar)/2 and the second-order equilibrium
//   f_q^eq = w_q rho [1 + 3 c.u + 9/2 (c.u)^2 - 3/2 u^2],
// TRT relaxes the symmetric part at omega+ = 1/tau (which sets the viscosity
// nu = (tau - 1/2)/3) and the antisymmetric part at omega-, chosen through
// the magic parameter Lambda = (1/omega+ - 1/2)(1/omega- - 1/2)
// (Ginzburg, Verhaeghe & d'Humieres 2008). BGK is the case omega- = omega+.
// Guo, Zheng & Shi (2002) forcing with force density F:
//   u = (sum_q f_q c_q + F/2) / rho,
//   S_q = w_q [3 (c_q - u) + 9 (c_q.u) c_q] . F,
// split into S^+ = w_q [9 (c.u)(c.F) - 3 u.F] and S^- = 3 w_q c.F, each
// scaled by (1 - omega/2) with its own rate.
// Partially saturated cells (Noble & Torczynski 1998; Owen et al. 2011):
//   f_q <- f_q + (1 - B) Omega^TRT_q + B Omega^s_q,
// with, f^eq(u) of the fluid and f^eq(u_s) of the solid velocity u_s,
//   SC1: Omega^s_q = [f_qbar - f^eq_qbar(u)] - [f_q - f^eq_q(u_s)]
//   SC2: Omega^s_q = f^eq_q(u_s) - f_q + (1 - omega)(f_q - f^eq_q(u))
//   SC3: Omega^s_q = [f_qbar - f^eq_qbar(u_s)] - [f_q - f^eq_q(u_s)]
// (SC2 with omega+ on the symmetric, omega- on the antisymmetric part), and
// the momentum handed to the solid F_s = -sum_q c_q B Omega^s_q.
//
// Each operator's parts are Omega^s+- = a+- f+- + b+- f^eq+-(u) + c+- f^eq+-(u_s)
// (SolidTerm), so a covered cell relaxes like the fluid with coefficients
// set once per cell: f_q <- f_q - D+ - D-, f_qbar <- f_qbar - D+ + D-,
//   D+- = P+- f+- + Q+- f^eq+-(u) + R+- f^eq+-(u_s),
//   P = (1 - B) omega - B a,  Q = -(1 - B) omega - B b,  R = -B c,
// and, as sum_q c_q f^eq_q(u) = rho u on the lattice, the momentum in closed form
//   F_s = -B [a- j + b- rho u + c- rho u_s],  j = sum_q c_q f_q.
#include "framework/fluid/Simd.hpp"

namespace oobleck::fluid {

struct Relaxation {
  double omega_plus = 1.0;
  double omega_minus = 1.0;

  static Relaxation bgk(double tau) { return {1.0 / tau, 1.0 / tau}; }
  static Relaxation trt(double tau, double magic) { return {1.0 / tau, 1.0 / (magic / (tau - 0.5) + 0.5)}; }
};

/// The solid collision operators of Owen, Leonardi & Feng (Int. J. Numer.
/// Meth. Eng. 87, 66, 2011), eqs. 28, 29 and 33; `none` is a cell without a
/// solid term (the kernels' plain fluid path), never a coverage's operator.
enum class SolidOperator { none, sc1, sc2, sc3 };

/// A covered cell's solid weight and velocity, and what it hands the solid.
template <class T>
struct SolidCell {
  T weight{};                 // B
  T ux{}, uy{}, uz{};         // solid velocity at the cell centre
  T fx{}, fy{}, fz{}, rho{};  // out: momentum handed to the solid, density
};

/// Operator SC<Solid>'s Omega^s = a f + b f^eq(u) + c f^eq(u_s), on the
/// symmetric (plus) and antisymmetric (minus) parts (Owen et al. 2011, eqs. 28, 29, 33).
struct SolidTerm {
  double a, b, c;
  template <SolidOperator Solid>
  static SolidTerm plus(const Relaxation& r) {
    if constexpr (Solid == SolidOperator::sc1) return {0.0, -1.0, 1.0};
    if constexpr (Solid == SolidOperator::sc2) return {-r.omega_plus, r.omega_plus - 1.0, 1.0};
    return {0.0, 0.0, 0.0};
  }
  template <SolidOperator Solid>
  static SolidTerm minus(const Relaxation& r) {
    if constexpr (Solid == SolidOperator::sc1) return {-2.0, 1.0, 1.0};
    if constexpr (Solid == SolidOperator::sc2) return {-r.omega_minus, r.omega_minus - 1.0, 1.0};
    return {-2.0, 0.0, 2.0};
  }
};

/// Relaxes the populations f[0..Q) in place. `Forced` adds the Guo source
/// for the uniform force density (fx, fy, fz); `Solid` the solid term.
template <class S, bool Forced, SolidOperator Solid = SolidOperator::none, class T>
inline __attribute__((always_inline)) void collide_trt(T* f, const Relaxation& r, double fx, double fy, double fz,
                                                       SolidCell<T>* solid = nullptr) {
  T rho = f[0], jx{}, jy{}, jz{};
  static_for<1, S::Q>([&](auto q_) {
    constexpr int q = decltype(q_)::value;
    rho += f[q];
    add_scaled<S::c[q][0]>(jx, f[q]);
    add_scaled<S::c[q][1]>(jy, f[q]);
    add_scaled<S::c[q][2]>(jz, f[q]);
  });
  const T inv_rho = 1.0 / rho;
  const T ux = (Forced ? jx + 0.5 * fx : jx) * inv_rho, uy = (Forced ? jy + 0.5 * fy : jy) * inv_rho,
          uz = (Forced ? jz + 0.5 * fz : jz) * inv_rho;
  const T usq = 1.5 * (ux * ux + uy * uy + uz * uz);
  const double op = r.omega_plus, om = r.omega_minus;
  const double source_plus = 1.0 - 0.5 * op, source_minus = 1.0 - 0.5 * om;
  T uF{};
  if constexpr (Forced) uF = ux * fx + uy * fy + uz * fz;

  if constexpr (Solid == SolidOperator::none) {
    const T eq = S::w[0] * rho * (1.0 - usq);
    T d = op * (f[0] - eq);
    if constexpr (Forced) d += (source_plus * S::w[0] * 3.0) * uF;
    f[0] -= d;
    static_for<1, S::Q, 2>([&](auto k_) {
      constexpr int k = decltype(k_)::value;
      constexpr double w = S::w[k];
      T cu{};
      add_scaled<S::c[k][0]>(cu, ux);
      add_scaled<S::c[k][1]>(cu, uy);
      add_scaled<S::c[k][2]>(cu, uz);
      const T w_rho = w * rho;
      const T eq_plus = w_rho * (1.0 + 4.5 * cu * cu - usq), eq_minus = 3.0 * w_rho * cu;
      const T f_plus = 0.5 * (f[k] + f[k + 1]), f_minus = 0.5 * (f[k] - f[k + 1]);
      T d_plus = op * (f_plus - eq_plus);
      T d_minus = om * (f_minus - eq_minus);
      if constexpr (Forced) {
        const double cF = S::c[k][0] * fx + S::c[k][1] * fy + S::c[k][2] * fz;
        d_plus -= (source_plus * w) * (9.0 * cF * cu - 3.0 * uF);
        d_minus -= source_minus * w * 3.0 * cF;
      }
      f[k] -= d_plus + d_minus;
      f[k + 1] -= d_plus - d_minus;
    });
  } else {
    const SolidTerm sp = SolidTerm::plus<Solid>(r), sm = SolidTerm::minus<Solid>(r);
    const T B = solid->weight, keep = 1.0 - B;
    const T sx = solid->ux, sy = solid->uy, sz = solid->uz;
    const T ssq = 1.5 * (sx * sx + sy * sy + sz * sz);
    // D+ = P+ f+ + w [E + Qc (c.u)^2 + Rc (c.u_s)^2], D- = P- f- + w [Qd c.u + Rd c.u_s]:
    // P halved for f_k +- f_kbar, and rho and the equilibria's factors folded in.
    const T Pp = 0.5 * (keep * op - B * sp.a), Qp = -(keep * op + B * sp.b) * rho, Rp = -B * sp.c * rho;
    const T Pm = 0.5 * (keep * om - B * sm.a), Qd = -3.0 * (keep * om + B * sm.b) * rho, Rd = -3.0 * B * sm.c * rho;
    const T E = Qp * (1.0 - usq) + Rp * (1.0 - ssq), Qc = 4.5 * Qp, Rc = 4.5 * Rp;
    [[maybe_unused]] T keep_plus{}, keep_minus{};  // the fluid's share of the Guo source
    if constexpr (Forced) keep_plus = keep * source_plus, keep_minus = keep * source_minus;

    T d = 2.0 * Pp * f[0] + S::w[0] * E;
    if constexpr (Forced) d += keep_plus * (S::w[0] * 3.0) * uF;
    f[0] -= d;
    static_for<1, S::Q, 2>([&](auto k_) {
      constexpr int k = decltype(k_)::value;
      constexpr double w = S::w[k];
      T cu{}, cs{};
      add_scaled<S::c[k][0]>(cu, ux);
      add_scaled<S::c[k][1]>(cu, uy);
      add_scaled<S::c[k][2]>(cu, uz);
      add_scaled<S::c[k][0]>(cs, sx);
      add_scaled<S::c[k][1]>(cs, sy);
      add_scaled<S::c[k][2]>(cs, sz);
      T d_plus = Pp * (f[k] + f[k + 1]) + w * (E + Qc * cu * cu + Rc * cs * cs);
      T d_minus = Pm * (f[k] - f[k + 1]) + w * (Qd * cu + Rd * cs);
      if constexpr (Forced) {
        const double cF = S::c[k][0] * fx + S::c[k][1] * fy + S::c[k][2] * fz;
        d_plus -= keep_plus * (w * (9.0 * cF * cu - 3.0 * uF));
        d_minus -= keep_minus * (w * 3.0 * cF);
      }
      f[k] -= d_plus + d_minus;
      f[k + 1] -= d_plus - d_minus;
    });
    // F_s = -B [a- j + b- rho u + c- rho u_s], j the momentum before the collision.
    const T Ba = -B * sm.a, Bb = -B * sm.b * rho, Bc = -B * sm.c * rho;
    solid->fx = Ba * jx + Bb * ux + Bc * sx;
    solid->fy = Ba * jy + Bb * uy + Bc * sy;
    solid->fz = Ba * jz + Bb * uz + Bc * sz;
    solid->rho = rho;
  }
}

}  // namespace oobleck::fluid
