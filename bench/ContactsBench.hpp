#pragma once
// `oobleck bench contacts`: the short-range pipeline on the paper's system
// without a lattice (96 x 64 x 96, a = 4 +- 0.2 cells, phi = 0.56,
// Lees-Edwards shear, Stokes drag): lubrication, repulsion, critical load
// and Luding friction, in pairs per second per sub-step, and the adaptive
// sub-steps per fluid step at sigma / sigma_0 = 1, 10, 100, where
// sigma = eta_f gamma_dot is the imposed viscous stress scale and
// sigma_0 = F_CL / (6 pi a^2) (the flow and the contact stiffness stay the
// same, F_CL falls), each with implicit and explicit lubrication.

namespace oobleck::bench {

struct ContactsBenchOptions {
  int steps = 10;
  bool stability_only = false;  // only the stability table, which times nothing
};

int bench_contacts(const ContactsBenchOptions& options);

}  // namespace oobleck::bench
