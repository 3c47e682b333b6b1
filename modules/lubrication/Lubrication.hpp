#pragma once
// lubrication: fills the pair pipeline's lubrication slot with the
// Jeffrey-Onishi near-contact resistance less its lattice-resolved part
// (JeffreyOnishi.hpp). Each term (squeeze, shear, rotation) has its own
// cutoff (default one lattice spacing, the reach of the resolved fluid) and
// is switched off by a cutoff of 0.
// integration: explicit applies the resistance to the velocities at the
// start of the sub-step; the stable interval of a pair is then twice its
// relaxation time m_red / R (R = 6 pi eta [a_eff^2 / h + ...] for squeeze,
// 6 pi eta A ln(h_c/h) for shear), which at h ~ 1e-3 a asks for hundreds of
// sub-steps. integration: implicit instead damps each pair's relative
// normal and sliding velocity over the sub-step as if alone: the pipeline
// evaluates it last, on the velocities the bodies would reach under all
// other loads, and R / (1 + R dt / m_red) on those is backward Euler for
// the pair (unconditionally stable, and the right terminal velocity F / R);
// it sets no stable interval, the gap criterion of the sub-steps still
// applies. bench/README.md compares the two. Under the pipeline's own
// implicit integration (contacts.integration: implicit) the law gives its
// squeeze and shear resistances to the network solve instead, and this key
// is not used.
#include "framework/contacts/LawModule.hpp"
#include "framework/contacts/PairLaw.hpp"
#include "modules/lubrication/JeffreyOnishi.hpp"

namespace oobleck {

class LubricationLaw final : public contacts::LubricationLaw {
 public:
  LubricationLaw(JeffreyOnishi law, bool implicit) : law_(law), implicit_(implicit) {}
  double range() const override;
  double stable_interval(const contacts::PairState& pair) const override;
  void evaluate(std::span<const contacts::PairState> pairs, double dt,
                std::span<contacts::PairLoad> loads) const override;
  std::string describe() const override;
  bool implicit() const override { return implicit_; }
  bool linearized() const override { return true; }
  contacts::PairResponse response(const contacts::PairState& pair) const override;

 private:
  JeffreyOnishi law_;
  bool implicit_;
};

class Lubrication final : public contacts::LawModule {
 public:
  static const Schema& schema();
  void configure(const ConfigNode& own, Simulation& sim) override;
  Access access() const override { return {{"bodies.pose"}, {"contacts.lubrication_law"}}; }
};

}  // namespace oobleck
