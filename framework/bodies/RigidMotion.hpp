#pragma once
// Rigid-body time integration over one sub-step of length h.
//
// Translation: leapfrog (kick-drift), v += h F/m, x += h v, with F the held
// hydrodynamic force, the constant external force and the sub-step's others.
// Rotation: kick the space-frame angular momentum, L += h T, then rotate
// freely by the symplectic splitting of Dullweber, Leimkuhler & McLachlan
// (J. Chem. Phys. 107, 5840, 1997): with body-frame pi = R^T L and the
// flows of H_k = pi_k^2 / (2 I_k), the sequence 1(h/2) 2(h/2) 3(h) 2(h/2) 1(h/2),
// each a rotation of the body about its axis k by theta = s pi_k / I_k
// (q <- q (x) q_k(theta), pi <- R_k(theta)^T pi). It conserves |L| exactly,
// keeps energy bounded for asymmetric bodies, and renormalises q each step.
// A body with equal principal moments (a sphere) turns exactly instead:
// omega = L / I is constant, q <- exp(h omega / 2) (x) q, one sine and cosine
// where the splitting takes ten.
// Prescribed bodies move at their given velocity and angular velocity.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "framework/bodies/Bodies.hpp"

namespace oobleck::bodies {

/// One sub-step for every body; spheres' world positions are updated.
void advance(Bodies& bodies, double h);

/// Torque-free rotation of one body over h; L is the space-frame angular
/// momentum (unchanged by construction), `inertia` the principal moments.
void rotate_free(Eigen::Quaterniond& orientation, const Eigen::Vector3d& angular_momentum,
                 const Eigen::Vector3d& inertia, double h);

}  // namespace oobleck::bodies
