#pragma once
// Lattice units and their link to SI. Internally dx = dt = 1 and the fluid
// density is 1; a physical scenario fixes dx (units.dx), the relaxation time
// tau and the fluid's viscosity eta and density rho, which give
//   nu_lattice = (tau - 1/2) / 3,  dt = nu_lattice dx^2 / (eta / rho)
// (Kruger et al., The Lattice Boltzmann Method, 2017, sec. 7.2).
// Units also keeps the report of dimensionless groups that decide the physics
// (Mach number, lattice shear rate, ...) and warns above their limits.
//
// Stokes rescaling (DESIGN.md sec. 2): a scenario whose physical shear rate
// would need more fluid steps than run.max_steps runs s times faster. In the
// Stokes limit an overdamped suspension depends only on lengths, the
// viscosity, the force scales and the strain, so raising every rate and
// force scale by s at fixed viscosity (eta gamma_dot a^2 / F_CL fixed) is
// time running s times faster: the same strain in 1/s of the steps. The
// conversions carry the factor (to_lattice multiplies a quantity by
// s^stokes_exponent, to_si divides it out), so inputs and outputs stay
// physical. Inertia is not rescaled: the simulated Re_p and St are s times
// the physical ones and must stay small.
#include <optional>
#include <string>
#include <vector>

#include "framework/core/Dimension.hpp"

namespace oobleck {

class ConfigNode;
class Schema;

/// One line of the units report: a dimensionless group and its warning limit.
struct DimensionlessGroup {
  std::string name;
  double value = 0.0;
  std::optional<double> limit;  // warn when value exceeds it
  std::string meaning;
  bool exceeded() const { return limit && value > *limit; }
};

class Units {
 public:
  /// The `units` block: dx, tau and the report limits.
  static const Schema& schema();
  /// The `fluid` block: the suspending fluid's viscosity and density (SI).
  static const Schema& fluid_schema();
  /// Builds from the validated `units` block and, in SI scenarios, the `fluid` block.
  static Units from_config(const ConfigNode& units, const ConfigNode& fluid);

  /// Everything in lattice units; the viscosity follows from tau.
  static Units lattice(double tau);
  static Units physical(double dx, double tau, double viscosity, double density);

  /// Runs s >= 1 times faster than the physical system (Stokes rescaling).
  void set_stokes_scale(double s);
  double stokes_scale() const { return stokes_scale_; }
  bool stokes_rescaled() const { return stokes_scale_ != 1.0; }
  /// The power of s by which a quantity of dimension d is raised: -1 for a
  /// time, +1 for rates, velocities, forces, energies, stresses,
  /// stiffnesses and body-force densities, 0 for lengths, viscosities,
  /// dashpots and the inertial quantities (mass, density). InputError for a
  /// dimension without a Stokes-frame meaning.
  static int stokes_exponent(Dimension d);
  /// Records that a scenario key was rescaled, for the report.
  void note_rescaled(const std::string& key, Dimension d) const;
  const std::vector<std::string>& rescaled_keys() const { return rescaled_keys_; }

  bool physical() const { return physical_; }
  double dx() const { return dx_; }  // m per lattice spacing (1 in lattice units)
  double dt() const { return dt_; }  // s per fluid step (1 in lattice units)
  double tau() const { return tau_; }
  double viscosity_lattice() const { return (tau_ - 0.5) / 3.0; }  // kinematic, dx^2/dt
  double mach_limit() const { return mach_limit_; }
  /// How far past mach_limit a lattice flow is refused rather than warned about.
  static constexpr double kMachRefusal = 5.0;

  /// SI value -> lattice value of a quantity of dimension d.
  double to_lattice(double si, Dimension d) const { return si / scale(d); }
  /// Lattice value -> SI (identity in lattice units).
  double to_si(double lattice, Dimension d) const { return lattice * scale(d); }
  /// Unit label for output: the SI unit, or "lattice" when not physical.
  std::string label(Dimension d) const;

  /// Adds (or replaces) a group in the report.
  void report(std::string name, double value, std::optional<double> limit, std::string meaning);
  const std::vector<DimensionlessGroup>& groups() const { return groups_; }
  /// The reported group of that name, or null.
  const DimensionlessGroup* group(std::string_view name) const;
  /// Multi-line text for `oobleck check` and the log.
  std::string describe() const;

 private:
  double scale(Dimension d) const;

  bool physical_ = false;
  double dx_ = 1.0, dt_ = 1.0, tau_ = 1.0;
  double stokes_scale_ = 1.0;
  mutable std::vector<std::string> rescaled_keys_;  // "modules.critical_load.force (x s)"

  double density_ = 1.0;  // kg/m^3: mass unit is density * dx^3
  double mach_limit_ = 0.1;
  std::vector<DimensionlessGroup> groups_;
};

}  // namespace oobleck
