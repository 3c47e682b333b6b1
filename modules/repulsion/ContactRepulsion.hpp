#pragma once
// The contact repulsion layer of Lorenz et al. (2018) used by the paper
// (Methods, eq. 1; thickness d_c ~ 0.001 R after Mari et al. 2014):
//   F_rep = -c0 (d - d_c)^2 / (d d_c^2) e_h   for gap d <= d_c,   0 beyond,
// e_h the unit vector from i to j, so the force pushes the spheres apart.
// It diverges as 1/d; a gap at or below zero (an overlap, which the
// sub-steps should prevent) is evaluated at d = smallest_gap so the force
// stays finite. Lattice units.
#include <algorithm>

namespace oobleck {

struct ContactRepulsion {
  double c0;            // repulsion coefficient [force dx]
  double thickness;     // d_c [dx]
  double smallest_gap;  // where an overlap is evaluated [dx]

  /// |F_rep| at gap d.
  double magnitude(double d) const {
    if (d >= thickness) return 0.0;
    const double g = std::max(d, smallest_gap), s = g - thickness;
    return c0 * s * s / (g * thickness * thickness);
  }
  /// |dF_rep/dd| = c0 (d_c^2 - d^2) / (d^2 d_c^2), the contact's spring constant.
  double stiffness(double d) const {
    if (d >= thickness) return 0.0;
    const double g = std::max(d, smallest_gap);
    return c0 * (thickness * thickness - g * g) / (g * g * thickness * thickness);
  }
};

}  // namespace oobleck
