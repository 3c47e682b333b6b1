#pragma once
// Friction gates: which pairs are frictional, and with what normal force.
//
// critical_load (Mari, Seto, Morris & Denn 2014; the paper's eq. 2): a pair
// is frictional while its repulsive normal force |F_rep| >= F_CL, and
// friction then works with F_norm,fric = |F_rep| - F_CL. The onset stress
// sigma_0 = F_CL / (6 pi R^2) is reported with the units.
// coulomb: every pair with a normal load is frictional with F_norm,fric =
// |F_rep| (plain Coulomb friction, the gate to compare against).
// Swapping one for the other is renaming one key of the scenario.
#include "framework/contacts/LawModule.hpp"
#include "framework/contacts/PairLaw.hpp"

namespace oobleck {

/// Frictional while |F_n| >= critical_load, with F_n - critical_load.
struct CriticalLoadGate final : contacts::FrictionGate {
  explicit CriticalLoadGate(double critical_load) : critical_load(critical_load) {}
  void evaluate(std::span<const double> normal_force, std::span<std::uint8_t> frictional,
                std::span<double> friction_normal_force) const override;
  std::string describe() const override;
  double critical_load;  // F_CL [force]
};

class CriticalLoad final : public contacts::LawModule {
 public:
  static const Schema& schema();
  void configure(const ConfigNode& own, Simulation& sim) override;
  Access access() const override { return {{"bodies.pose"}, {"contacts.friction_gate"}}; }
  Requirements requirements() const override { return {{"contacts.normal_law"}}; }
};

class Coulomb final : public contacts::LawModule {
 public:
  static const Schema& schema();
  void configure(const ConfigNode& own, Simulation& sim) override;
  Access access() const override { return {{"bodies.pose"}, {"contacts.friction_gate"}}; }
  Requirements requirements() const override { return {{"contacts.normal_law"}}; }
};

}  // namespace oobleck
