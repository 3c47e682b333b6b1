#pragma once
// Coordination numbers from the contact store. A contact is a pair whose
// normal law pushes (|F_n| > 0, i.e. gap <= d_c for the repulsion layer);
// clumps count every contact of their spheres.
//   Z     = 2 contacts / bodies (the paper's definition, rattlers included)
//   Z_nr  the same over the force-bearing backbone: bodies with fewer than
//         `least` contacts (rattlers: 4 = d + 1 for frictionless spheres, 2
//         for frictional ones) are removed, repeatedly, with their contacts
//         (as in O'Hern et al. 2003 and Silbert 2010).
//   f_p   bodies with at least one frictional contact / bodies: the paper's
//         f, "the fraction of particles in the system that have frictional
//         contacts" (Results, eq. 4; Mari et al. 2014), where the pipeline's
//         frictional_fraction counts contacts.
#include <vector>

#include "framework/bodies/Bodies.hpp"
#include "framework/contacts/ContactStore.hpp"

namespace oobleck::contacts {

struct Coordination {
  long contacts = 0;      // pairs the normal law pushes
  long frictional = 0;    // pairs the friction gate holds frictional
  long frictional_bodies = 0;  // bodies with at least one of them
  double all = 0.0;       // Z
  double backbone = 0.0;  // Z_nr
  long rattlers = 0;
};

/// `scratch` holds per-body counts between calls (no allocation once sized).
Coordination coordination(const ContactStore& store, const bodies::Bodies& bodies, int least,
                          std::vector<int>& scratch);

}  // namespace oobleck::contacts
