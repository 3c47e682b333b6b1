#pragma once
// The slots of the pair pipeline (DESIGN.md sec. 2, STYLE.md "Contact laws").
// This header is the public interface a friction-law plugin includes.
//
// Each fluid sub-step the pipeline walks the neighbour pairs once, in
// batches, and fills the slots in order:
//   LubricationLaw  hydrodynamic pair resistance below the lattice's reach
//   NormalLaw       contact repulsion; gives |F_n|, the normal load
//   FrictionGate    which pairs are frictional, and the normal force for friction
//   TangentialLaw   the friction force from the gated normal force and history
// An empty slot costs nothing. Laws see one pair's geometry and kinematics
// (PairState), never the rest of the simulation, and write a PairLoad: the
// force on sphere i (sphere j gets its opposite, so action equals reaction
// exactly) and torques about the two sphere centres. All in lattice units.
#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace oobleck::contacts {

/// One pair of spheres i and j of different bodies, at the current sub-step.
struct PairState {
  Eigen::Vector3d normal;            // unit vector from centre i to the nearest image of centre j
  double gap;                        // surface gap h = |x_j - x_i| - a_i - a_j                   [dx]
  double radius_i, radius_j;         // [dx]
  Eigen::Vector3d velocity;          // v_i - v_j of the sphere centres (Lees-Edwards image of j)  [dx/dt]
  Eigen::Vector3d omega_i, omega_j;  // angular velocities of their bodies                 [1/dt]
  double reduced_mass;  // m_i m_j / (m_i + m_j) of the bodies (the free one's mass if the other is prescribed)

  /// Arms from the centres to the contact point, the middle of the gap.
  double arm_i() const { return radius_i + 0.5 * gap; }
  double arm_j() const { return radius_j + 0.5 * gap; }
  /// Velocity of i's surface point relative to j's at the contact:
  /// v_i - v_j + omega_i x (l_i n) + omega_j x (l_j n).
  Eigen::Vector3d contact_velocity() const { return velocity + (arm_i() * omega_i + arm_j() * omega_j).cross(normal); }
  /// Its part in the tangent plane.
  Eigen::Vector3d tangential_velocity() const {
    const Eigen::Vector3d v = contact_velocity();
    return v - v.dot(normal) * normal;
  }
  /// Normal approach speed, -dh/dt (> 0 while closing).
  double approach_speed() const { return velocity.dot(normal); }
};

/// What a law puts on a pair: force on sphere i (j receives -force), and
/// torques about the centres of i and j.
struct PairLoad {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_i = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_j = Eigen::Vector3d::Zero();

  /// A force on i acting at the contact point (j gets -f there).
  static PairLoad at_contact(const PairState& p, const Eigen::Vector3d& f) {
    const Eigen::Vector3d t = p.normal.cross(f);
    return {f, p.arm_i() * t, p.arm_j() * t};
  }
};

/// How a value of a pair's history transforms when a neighbour-list rebuild
/// lists the pair with i and j exchanged: kept (even), or negated (odd), as
/// a displacement of i relative to j is.
enum class Parity : std::uint8_t { even, odd };

/// What a tangential law keeps per pair across sub-steps, neighbour-list
/// rebuilds and checkpoints: a number of doubles, each with its parity
/// under i <-> j. The framework's ContactStore holds them; the law owns
/// their meaning. Luding's and Cundall-Strack's sliding springs are one odd
/// vector; a rolling spring, built from (omega_i - omega_j) x n, adds an
/// even one.
struct HistoryLayout {
  std::vector<Parity> parity;  // one per value

  std::size_t size() const { return parity.size(); }
  /// Vectors of three values each, with these parities.
  static HistoryLayout vectors(std::initializer_list<Parity> each) {
    HistoryLayout layout;
    for (const Parity p : each) layout.parity.insert(layout.parity.end(), 3, p);
    return layout;
  }
};

/// One pair's history as its tangential law reads and writes it, a view on
/// the ContactStore's values. All values are zero and engaged() false when
/// the pair is new or its friction gate has closed.
class PairHistory {
 public:
  PairHistory(double* values, std::size_t size, std::uint8_t* engaged)
      : values_(values), size_(size), engaged_(engaged) {}
  std::size_t size() const { return size_; }
  double& value(std::size_t v) const { return values_[v]; }
  /// The three values from `first` on, as a vector.
  Eigen::Map<Eigen::Vector3d> vector(std::size_t first) const { return Eigen::Map<Eigen::Vector3d>(values_ + first); }
  bool engaged() const { return *engaged_ != 0; }
  void engage() const { *engaged_ = 1; }
  /// Back to a new pair's history.
  void clear() const {
    std::fill(values_, values_ + size_, 0.0);
    *engaged_ = 0;
  }

 private:
  double* values_;
  std::size_t size_;
  std::uint8_t* engaged_;
};

/// The histories of consecutive pairs: pair k's values at values + k size.
class PairHistories {
 public:
  PairHistories(double* values, std::size_t size, std::uint8_t* engaged, std::size_t count)
      : values_(values), size_(size), engaged_(engaged), count_(count) {}
  PairHistory operator[](std::size_t k) const { return {values_ + k * size_, size_, engaged_ + k}; }
  std::size_t size() const { return count_; }

 private:
  double* values_;
  std::size_t size_;
  std::uint8_t* engaged_;
  std::size_t count_;
};

/// How a law's load on a pair answers, over one sub-step, a change dw of the
/// pair's contact velocity and dw_i, dw_j of the bodies' angular velocities:
///   dF_i = -(normal n n^T + tangential P) dw                 (at the contact point)
///   dT_i = -P (rotation_ii dw_i + rotation_ij dw_j),  dT_j = -P (rotation_ij dw_i + rotation_jj dw_j)
/// with P = I - n n^T; normal, tangential >= 0 [force time/length] and the
/// rotation block positive semi-definite [force length time]. The pair
/// pipeline's implicit integration solves for the bodies' velocities with it
/// (ImplicitNetwork.hpp); a response at least as large as the law's own, in
/// every direction, keeps that step stable.
struct PairResponse {
  double normal = 0.0;
  double tangential = 0.0;
  double rotation_ii = 0.0, rotation_ij = 0.0, rotation_jj = 0.0;
};

/// A friction law's force over one sub-step as a linear function of the
/// tangential contact velocity w_t while the pair sticks:
///   F(w_t) = force - resistance w_t                 (on i, at the contact point)
/// e.g. force = -k_t xi_0, resistance = dt k_t + gamma_t for a linear spring
/// xi_0 + dt w_t with a dashpot, and whether it sticks at the pair's given
/// velocity (holds: static friction; false: the pair slides).
struct TangentialResponse {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  double resistance = 0.0;
  bool holds = false;
};

/// What every slot's law answers besides its forces.
class PairLaw {
 public:
  virtual ~PairLaw() = default;
  /// Largest surface gap at which the law acts (sizes the neighbour list).
  virtual double range() const = 0;
  /// Longest sub-step that integrates this pair stably (infinity: no limit).
  virtual double stable_interval(const PairState& pair) const {
    (void)pair;
    return std::numeric_limits<double>::infinity();
  }
  /// True where the law gives its linear response (the `response` or
  /// `stiffness` of its slot): the implicit integration then takes the law
  /// into its solve, and its stable interval no longer bounds the sub-step.
  virtual bool linearized() const { return false; }
  /// One line for the printed pipeline.
  virtual std::string describe() const = 0;
};

class LubricationLaw : public PairLaw {
 public:
  /// Loads over a sub-step of length dt (an implicit law uses dt); dt = 0:
  /// the plain resistance on the pairs' velocities.
  virtual void evaluate(std::span<const PairState> pairs, double dt, std::span<PairLoad> loads) const = 0;
  /// The resistances -dF/dw now, normal (squeeze) and tangential (shear).
  virtual PairResponse response(const PairState& pair) const {
    (void)pair;
    return {};
  }
  /// An implicit law is evaluated after the other slots, on the velocities
  /// the bodies would reach over the sub-step under all other loads, so that
  /// R / (1 + R dt / m) applied to them is backward Euler for the pair.
  virtual bool implicit() const { return false; }
};

class NormalLaw : public PairLaw {
 public:
  /// Writes each pair's load and the magnitude of its repulsive normal force
  /// (>= 0). A pair at or below zero gap must still get a finite force.
  virtual void evaluate(std::span<const PairState> pairs, std::span<double> normal_force,
                        std::span<PairLoad> loads) const = 0;
  /// The contact's spring constant -d|F_n|/dh at the pair's gap (>= 0).
  virtual double stiffness(const PairState& pair) const {
    (void)pair;
    return 0.0;
  }
};

class FrictionGate {
 public:
  virtual ~FrictionGate() = default;
  /// From the normal load |F_n|: whether each pair is frictional (1) and the
  /// normal force available to friction (0 where not frictional).
  virtual void evaluate(std::span<const double> normal_force, std::span<std::uint8_t> frictional,
                        std::span<double> friction_normal_force) const = 0;
  virtual std::string describe() const = 0;
};

class TangentialLaw : public PairLaw {
 public:
  /// Friction over a sub-step of length dt. Only pairs with frictional[k] = 1
  /// are to be loaded; the pipeline has already cleared the history of the
  /// others and leaves their loads zero. range() of a tangential law is 0:
  /// it acts where the gate says.
  virtual void evaluate(std::span<const PairState> pairs, std::span<const std::uint8_t> frictional,
                        std::span<const double> friction_normal_force, const PairHistories& history, double dt,
                        std::span<PairLoad> loads) const = 0;
  /// The values it keeps per pair (none unless declared).
  virtual HistoryLayout history_layout() const { return {}; }
  /// The friction force's linear model over a sub-step dt from `history`
  /// (the pair's history at the sub-step's start), for the implicit
  /// integration (ImplicitNetwork.hpp); asked only of frictional pairs, and
  /// only where linearized() is true.
  virtual TangentialResponse response(const PairState& pair, double friction_normal_force,
                                      const PairHistory& history, double dt) const {
    (void)pair, (void)friction_normal_force, (void)history, (void)dt;
    return {};
  }
  double range() const override { return 0.0; }
};

}  // namespace oobleck::contacts
