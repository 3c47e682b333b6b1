#pragma once
// Near-contact hydrodynamic resistance of two unequal spheres: the singular
// terms of Jeffrey & Onishi (J. Fluid Mech. 139, 261, 1984) with the
// coefficients of Kim & Karrila (Microhydrodynamics, 1991, ch. 11), less
// what the lattice resolves (Nguyen & Ladd, Phys. Rev. E 66, 046708, 2002),
// so each term vanishes continuously at its cutoff h_c. Of each singular
// function s(h) (1/h or ln(1/h)) the correction keeps
//   constant subtraction:  s(h) - s(h_c)                      (Nguyen & Ladd)
//   linear subtraction:    s(h) - s(h_c) - s'(h_c) (h - h_c)  (force and slope continuous)
// below h_c. The linear form assumes the lattice keeps resolving the approach
// along the tangent at h_c, as the partially saturated method does: at
// a = 4 cells it brings the two-sphere squeeze within 5 % where the constant
// form overshoots by 20 % (scenarios/validation/two_sphere_squeeze.yaml).
//
// With lambda = a_j / a_i, h_r = max(h, h_min), D = v_i - v_j, P = I - n n,
// and [1/h], [ln] the subtracted functions:
//   squeeze   F_i = -6 pi eta [a_eff^2 [1/h] + a_i g2X [ln]] (n.D) n
//             a_eff = a_i a_j / (a_i + a_j),  g2X = lambda (1 + 7 lambda + lambda^2) / (5 (1 + lambda)^3)
//   shear     F_i = -6 pi eta L [A P D + B_i n x w_i + B_j n x w_j]
//             T_i = 6 pi eta L B_i n x D,  T_j = 6 pi eta L B_j n x D
//             A   = a_i (4/15) lambda (2 + lambda + 2 lambda^2) / (1 + lambda)^3
//             B_i = (2/3) a_i^2 g2B(lambda), B_j = (2/3) a_j^2 g2B(1/lambda), g2B(l) = -(1/5) l (4 + l) / (1 + l)^2
//   rotation  T_i = -6 pi eta L [C_ii P w_i + C_ij P w_j],  T_j = -6 pi eta L [C_ij P w_i + C_jj P w_j]
//             C_ii = (8/15) a_i^3 a_j / (a_i + a_j), C_jj likewise, C_ij = (2/15) a_i^2 a_j^2 / (a_i + a_j)
// with L = [ln] per term. The force on j is -F_i. The coefficients
// make a rigid motion of the pair force- and torque-free (A d + B_i + B_j = 0
// and C_ii + C_ij = -B_i d at contact, d = a_i + a_j). Lattice units.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <utility>

#include "framework/contacts/PairLaw.hpp"

namespace oobleck {

struct JeffreyOnishi {
  double viscosity;                                      // dynamic viscosity eta [mass/(length time)]
  double squeeze_cutoff, shear_cutoff, rotation_cutoff;  // h_c per term, 0: term off [dx]
  double smallest_gap;                                   // h_min [dx]
  bool linear_subtraction = true;

  /// 1/h less the part the lattice resolves, at h < h_c.
  double inverse(double h, double hc) const {
    return linear_subtraction ? 1.0 / h - 2.0 / hc + h / (hc * hc) : 1.0 / h - 1.0 / hc;
  }
  /// ln(1/h) less the part the lattice resolves, at h < h_c.
  double logarithm(double h, double hc) const {
    return linear_subtraction ? std::log(hc / h) - 1.0 + h / hc : std::log(hc / h);
  }

  /// [ln] of each term at gap h (0 at or beyond its cutoff); one logarithm
  /// where the cutoffs are the same, as by default.
  struct Logarithms {
    double squeeze = 0.0, shear = 0.0, rotation = 0.0;
  };
  Logarithms logarithms(double h) const {
    Logarithms L;
    if (h < squeeze_cutoff) L.squeeze = logarithm(h, squeeze_cutoff);
    if (h < shear_cutoff) L.shear = shear_cutoff == squeeze_cutoff ? L.squeeze : logarithm(h, shear_cutoff);
    if (h < rotation_cutoff)
      L.rotation = rotation_cutoff == shear_cutoff     ? L.shear
                   : rotation_cutoff == squeeze_cutoff ? L.squeeze
                                                       : logarithm(h, rotation_cutoff);
    return L;
  }

  /// Squeeze and shear resistances R = -dF/d(velocity) of the pair now (0 beyond the cutoffs).
  std::pair<double, double> resistance(const contacts::PairState& p) const {
    const double h = std::max(p.gap, smallest_gap);
    return resistance(p, h, logarithms(h));
  }
  /// The same at gap h = max(gap, h_min), given the terms' logarithms there.
  std::pair<double, double> resistance(const contacts::PairState& p, double h, const Logarithms& L) const {
    const double ai = p.radius_i, aj = p.radius_j, l = aj / ai, l1 = 1.0 + l;
    const double k = 6.0 * std::numbers::pi * viscosity;
    double squeeze = 0.0, shear = 0.0;
    if (h < squeeze_cutoff) {
      const double a_eff = ai * aj / (ai + aj);
      const double g2 = l * (1.0 + 7.0 * l + l * l) / (5.0 * l1 * l1 * l1);
      squeeze = k * (a_eff * a_eff * inverse(h, squeeze_cutoff) + ai * g2 * L.squeeze);
    }
    if (h < shear_cutoff) shear = k * L.shear * ai * (4.0 / 15.0) * l * (2.0 + l + 2.0 * l * l) / (l1 * l1 * l1);
    return {squeeze, shear};
  }

  /// The rotation term's torques per unit tangential angular velocity now,
  /// 6 pi eta L (C_ii, C_ij, C_jj) (0 beyond its cutoff).
  std::array<double, 3> rotation_resistance(const contacts::PairState& p) const {
    const double h = std::max(p.gap, smallest_gap);
    if (!(h < rotation_cutoff)) return {0.0, 0.0, 0.0};
    const double ai = p.radius_i, aj = p.radius_j, L = 6.0 * std::numbers::pi * viscosity * logarithms(h).rotation;
    return {L * (8.0 / 15.0) * ai * ai * ai * aj / (ai + aj), L * (2.0 / 15.0) * ai * ai * aj * aj / (ai + aj),
            L * (8.0 / 15.0) * aj * aj * aj * ai / (ai + aj)};
  }

  /// Load on the pair. dt > 0: backward Euler for the pair alone, each
  /// resistance R used as R / (1 + R dt / m_red).
  contacts::PairLoad operator()(const contacts::PairState& p, double dt = 0.0) const {
    contacts::PairLoad load;
    const double h = std::max(p.gap, smallest_gap);
    const double ai = p.radius_i, aj = p.radius_j, l = aj / ai;
    const double k = 6.0 * std::numbers::pi * viscosity;
    const Eigen::Vector3d& n = p.normal;
    const Eigen::Vector3d& D = p.velocity;
    const Logarithms logs = logarithms(h);
    const auto [squeeze, shear] = resistance(p, h, logs);
    auto damped = [&](double R) {
      return dt > 0.0 && std::isfinite(p.reduced_mass) ? 1.0 / (1.0 + R * dt / p.reduced_mass) : 1.0;
    };
    if (squeeze > 0.0) load.force -= squeeze * damped(squeeze) * n.dot(D) * n;
    if (shear > 0.0) {
      const double s = damped(shear), L = k * logs.shear * s;
      const double Bi = (2.0 / 3.0) * ai * ai * g2B(l), Bj = (2.0 / 3.0) * aj * aj * g2B(1.0 / l);
      load.force -= shear * s * (D - n.dot(D) * n) + L * n.cross(Bi * p.omega_i + Bj * p.omega_j);
      const Eigen::Vector3d nD = n.cross(D);
      load.torque_i += L * Bi * nD;
      load.torque_j += L * Bj * nD;
    }
    if (h < rotation_cutoff) {
      const double L = k * logs.rotation;
      const double Cii = (8.0 / 15.0) * ai * ai * ai * aj / (ai + aj);
      const double Cjj = (8.0 / 15.0) * aj * aj * aj * ai / (ai + aj);
      const double Cij = (2.0 / 15.0) * ai * ai * aj * aj / (ai + aj);
      const Eigen::Vector3d wi = p.omega_i - n.dot(p.omega_i) * n, wj = p.omega_j - n.dot(p.omega_j) * n;
      load.torque_i -= L * (Cii * wi + Cij * wj);
      load.torque_j -= L * (Cij * wi + Cjj * wj);
    }
    return load;
  }

  static double g2B(double l) { return -(1.0 / 5.0) * l * (4.0 + l) / ((1.0 + l) * (1.0 + l)); }
};

}  // namespace oobleck
