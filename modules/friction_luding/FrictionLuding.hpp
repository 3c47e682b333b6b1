#pragma once
// friction_luding: fills the tangential-law slot with Luding's static and
// kinetic spring (LudingSpring.hpp). mu sets mu_s = mu_k = mu_m (the paper's
// choice); mu_s and mu_k set them apart. The stable interval of a pair is
// sqrt(m_red / k_t); under contacts.integration: implicit the spring of a
// sticking pair is solved for (LudingSpring::response)
// and that interval no longer bounds the sub-step.
#include "framework/contacts/LawModule.hpp"
#include "framework/contacts/PairLaw.hpp"
#include "modules/friction_luding/LudingSpring.hpp"

namespace oobleck {

class LudingLaw final : public contacts::TangentialLaw {
 public:
  explicit LudingLaw(LudingSpring spring) : spring_(spring) {}
  double stable_interval(const contacts::PairState& pair) const override;
  void evaluate(std::span<const contacts::PairState> pairs, std::span<const std::uint8_t> frictional,
                std::span<const double> friction_normal_force, const contacts::PairHistories& history, double dt,
                std::span<contacts::PairLoad> loads) const override;
  contacts::HistoryLayout history_layout() const override { return LudingSpring::layout(); }
  bool linearized() const override { return true; }
  contacts::TangentialResponse response(const contacts::PairState& pair, double friction_normal_force,
                                       const contacts::PairHistory& history, double dt) const override;
  std::string describe() const override;

 private:
  LudingSpring spring_;
};

class FrictionLuding final : public contacts::LawModule {
 public:
  static const Schema& schema();
  void configure(const ConfigNode& own, Simulation& sim) override;
  Access access() const override { return {{"bodies.pose"}, {"contacts.tangential_law"}}; }
  Requirements requirements() const override { return {{"contacts.friction_gate"}}; }
};

}  // namespace oobleck
