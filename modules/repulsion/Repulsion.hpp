#pragma once
// repulsion: fills the pair pipeline's normal-law slot with the paper's
// contact layer (ContactRepulsion.hpp). d_c is given relative to the mean
// equivalent radius R (default 0.001 R) or as a length. The stable interval
// of a pair is sqrt(m_red / k) with k the layer's local spring constant.
#include "framework/contacts/LawModule.hpp"
#include "framework/contacts/PairLaw.hpp"
#include "modules/repulsion/ContactRepulsion.hpp"

namespace oobleck {

class RepulsionLaw final : public contacts::NormalLaw {
 public:
  explicit RepulsionLaw(ContactRepulsion law) : law_(law) {}
  double range() const override { return law_.thickness; }
  double stable_interval(const contacts::PairState& pair) const override;
  bool linearized() const override { return true; }
  double stiffness(const contacts::PairState& pair) const override { return law_.stiffness(pair.gap); }
  void evaluate(std::span<const contacts::PairState> pairs, std::span<double> normal_force,
                std::span<contacts::PairLoad> loads) const override;
  std::string describe() const override;

 private:
  ContactRepulsion law_;
};

class Repulsion final : public contacts::LawModule {
 public:
  static const Schema& schema();
  void configure(const ConfigNode& own, Simulation& sim) override;
  Access access() const override { return {{"bodies.pose"}, {"contacts.normal_law"}}; }
};

}  // namespace oobleck
