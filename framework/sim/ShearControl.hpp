#pragma once
// Stress-controlled shear (domain.shear_stress; the scenario's top-level
// `shear_control` block sets it up). Run adds it to the schedule when the
// domain imposes a stress. After each fluid step's observers it measures the
// suspension's shear stress sigma_xy (SuspensionStress.hpp: fluid,
// hydrodynamic and pair parts) and sets the next step's rate
// (Domain::set_shear_rate, which keeps the Lees-Edwards offset and the strain
// continuous), every `every` fluid steps. With the time dt since the last
// update, the starting rate rate_0 and w = min(1, rate_0 dt / relaxation):
//   s    <- s + w (sigma_xy - s)                                 the stress, low-passed over relaxation / rate_0
//   rate <- rate exp(gain w clamp(1 - s / sigma*, -10, 1))
// then bounded where the lattice stops carrying the flow (Mach_shear at the
// 5 units.mach_limit at which an imposed rate is refused, Re_p = 1). The
// control runs in time, as a rheometer's does, and on the stress itself, so
// that the time average of s, and so of sigma_xy, is held at sigma*: in
// strain units it would weight the instants of fast flow, where a
// suspension's stress is low, and on ln s the stress's spikes would raise its
// mean above the target. In
// time T = relaxation / rate_0, for a medium whose stress follows the rate at
// once as sigma ~ rate^n, x = ln(rate / rate*) and y = ln(s / sigma*) obey, near the target,
//   T y' = n x - y,    T x' = -gain y,
// with roots T lambda = (-1 +- sqrt(1 - 4 gain n)) / 2: stable for
// every gain > 0 and n > 0, critically damped at gain n = 1/4. The default
// gain 1/4 is that of a Newtonian fluid (n = 1), which settles to 1 % in
// about 13 T; a shear-thickening suspension (n > 1) settles
// faster and rings. The microstructure of a dense suspension changes over
// strains of 0.1 to 1: a relaxation well below that lets the rate follow the
// stress at a given microstructure (instantaneously n > 0), so the control
// holds the decreasing branch of an S-shaped flow curve, as a rheometer at
// imposed stress does (Mari et al., PNAS 112, 15326, 2015).
//
// The run's length: run.strain counts the strain the varying rate
// accumulates (Domain::strain); the clock's total_steps is re-estimated
// after every step from the strain still to go at the present rate, and a
// rate that has fallen below 1 % of the starting rate's estimate (the
// suspension jams at that stress) fails the run, keeping its checkpoint.
#include <optional>

#include "framework/core/Module.hpp"

namespace oobleck {

class Schema;

class ShearControl final : public Module {
 public:
  static const Schema& schema();

  ShearControl() : Module("shear_control") {}
  /// `own`: the shear_control block; `strain` the run's strain when run.strain gives its length.
  void configure(const ConfigNode& own, Simulation& sim, std::optional<double> strain);
  void configure(const ConfigNode& own, Simulation& sim) override { configure(own, sim, std::nullopt); }
  std::span<const Phase> phases() const override;
  void run(Phase phase, Simulation& sim) override;
  Access access() const override {
    return {{"timeseries", "lattice.populations", "bodies.pose", "bodies.fluid_load", "bodies.contact_load"},
            {"domain.shear"}};
  }
  std::string describe(Phase phase) const override;
  void archive(StateArchive& archive) override;

  /// The largest rate the lattice carries within its Mach and Re_p limits
  /// (infinite without a lattice).
  static double largest_rate(const Simulation& sim);

 private:
  double target_ = 0.0;          // sigma*, lattice units
  double gain_ = 0.25;           // dimensionless
  double relaxation_ = 0.02;     // strain
  double largest_rate_ = 0.0;    // lattice units
  double starting_rate_ = 0.0;   // lattice units: relaxation / starting_rate_ is the time scale
  double filtered_ = 0.0;        // s, lattice units
  bool measured_ = false;        // s holds a measurement
  long every_ = 1;               // fluid steps between updates
  double last_update_time_ = 0;  // lattice time of the last update
  std::optional<double> strain_;  // the run's strain, when it sets the length
  long longest_run_ = 0;          // steps past which the run counts as jammed
};

}  // namespace oobleck
