#pragma once
// Static and kinetic friction by a tangential spring (Luding, Granular
// Matter 10, 235, 2008, sec. 2.2; the paper's Methods). Per sub-step dt, for
// a frictional pair with normal force for friction F_n:
//   1. turn the spring xi into the current tangent plane and with the pair's
//      mean spin about the normal, keeping its length;
//   2. xi += v_t dt, v_t the tangential contact velocity of i relative to j;
//   3. trial force F = -k_t xi - gamma_t v_t;
//   4. static while |F| <= mu_s F_n; otherwise kinetic, F = mu_k F_n F/|F|,
//      and xi rescaled so that -k_t xi - gamma_t v_t = F.
// The force acts on i at the contact point (j receives -F there). The spring
// xi is the pair's history (kLayout: one vector, odd in i <-> j), created
// when the gate opens (not yet engaged) and dropped by the pipeline when it
// closes. Lattice units.
#include <Eigen/Geometry>

#include "framework/contacts/PairLaw.hpp"

namespace oobleck {

struct LudingSpring {
  /// The history it keeps per pair: xi, a displacement of i relative to j.
  static contacts::HistoryLayout layout() { return contacts::HistoryLayout::vectors({contacts::Parity::odd}); }

  double stiffness;   // k_t [force/length]
  double damping;     // gamma_t [force time/length]
  double mu_static;   // mu_s
  double mu_kinetic;  // mu_k <= mu_s

  /// Steps 1 to 3: the spring turned and stretched over dt, and the trial force.
  struct Trial {
    Eigen::Vector3d spring, force;
  };
  Trial trial(const contacts::PairState& p, const contacts::PairHistory& history, double dt) const {
    const Eigen::Vector3d& n = p.normal;
    Eigen::Vector3d xi = history.engaged() ? Eigen::Vector3d(history.vector(0)) : Eigen::Vector3d::Zero();
    const double length = xi.norm();
    if (length > 0.0) {
      xi -= xi.dot(n) * n;
      xi = Eigen::AngleAxisd(0.5 * (p.omega_i + p.omega_j).dot(n) * dt, n) * xi;
      const double projected = xi.norm();
      xi = projected > 0.0 ? Eigen::Vector3d(xi * (length / projected)) : Eigen::Vector3d::Zero();
    }
    const Eigen::Vector3d vt = p.tangential_velocity();
    xi += vt * dt;
    return {xi, -stiffness * xi - damping * vt};
  }

  /// Steps 1 to 3 as a linear function of v_t, -k_t xi' - (dt k_t +
  /// gamma_t) v_t (xi' the turned spring), and whether step 4 is static.
  contacts::TangentialResponse response(const contacts::PairState& p, double normal_force,
                                        const contacts::PairHistory& history, double dt) const {
    const Trial t = trial(p, history, dt);
    const double resistance = dt * stiffness + damping;
    return {t.force + resistance * p.tangential_velocity(), resistance, !(t.force.norm() > mu_static * normal_force)};
  }

  /// Advances the spring in `history` over dt and returns the friction force on i.
  Eigen::Vector3d operator()(const contacts::PairState& p, double normal_force, const contacts::PairHistory& history,
                             double dt) const {
    auto [xi, force] = trial(p, history, dt);
    const double magnitude = force.norm();
    if (magnitude > mu_static * normal_force) {
      force *= mu_kinetic * normal_force / magnitude;
      xi = -(force + damping * p.tangential_velocity()) / stiffness;
    }
    history.vector(0) = xi;
    history.engage();
    return force;
  }
};

}  // namespace oobleck
