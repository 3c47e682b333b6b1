#pragma once
// The linear system of the pair pipeline's implicit integration
// (contacts.integration: implicit; PairPipeline.hpp).
//
// Over a sub-step dt every pair's lubrication, normal load and friction answer a
// change dw of its contact velocity linearly (PairResponse): dF_i = -C_p dw with
//   C_p = c_n n n^T + c_t (I - n n^T),
//   c_n = R_n + dt k_n          squeeze resistance and the contact's spring constant -dF_n/dh,
//   c_t = R_t + dt k_t + g_t    shear resistance, and for a friction spring that holds over the
//                               step (static friction, contacts.implicit_friction) its constant
//                               and dashpot,
// and torques -P (r_ii dw_i + r_ij dw_j), -P (r_ij dw_i + r_jj dw_j) on the
// tangential angular velocities (lubrication's rotation term),
// w_p = J_p V the velocity of i's contact point relative to j's, V the
// bodies' velocities and angular velocities. The linearly implicit
// (Rosenbrock-) Euler step of the bodies' velocities is then
//   (M + dt J^T C J) dV = dt F(X_0, V_0),     V_1 = V_0 + dV,
// F the loads evaluated at the sub-step's start (the springs stretched by
// dt V_0: the normal load at h_0 - dt u_0, the friction spring's trial
// xi_0 + dt w_t), M the masses and the space-frame inertia tensors. The
// matrix is symmetric positive definite
// (C_p >= 0), so it is solved by conjugate gradients, preconditioned by the
// 3 x 3 translation and rotation blocks of each body (block Jacobi),
// matrix-free: one pass over the pairs and one over the bodies per iteration,
// both on all threads, each body summing its own pairs (no atomics, results
// independent of the thread count).
//
// Friction (contacts.implicit_friction, a tangential law that gives its
// TangentialResponse): every frictional pair enters the solve as a sticking
// spring, F(w_t) = -k_t xi_0 - (dt k_t + g_t) w_t, solved for like the
// normal spring. A pair whose law slides at the solved velocities (its
// trial force there above mu_s F_n) leaves the solve's springs, its sliding
// force at those velocities held constant, and the network is solved again
// (warm-started from the last solution), at most PairPipeline::kFrictionRounds
// times; a pair is never taken back, so the rounds end. The tangential law
// is then advanced from xi_0 on the final velocities V_1, so that the
// spring's history is the solve's, and the bodies receive its force there:
// that of the solve for a sticking pair, mu_k F_n for a sliding one, bounded
// whatever the step. Deciding stick or slip on the starting velocities
// instead fails for a stiff spring: any small w_t stretches it past mu_s
// F_n over the step, and the sliding force, held constant, reverses the
// pair's slip every step. The step stays stable at any length, but not
// accurate: over sub-steps longer than about half a frictional pair's
// spring interval sqrt(m_red / k_t) backward Euler damps the elastic
// response of the frictional network, its normal forces fall and fewer
// pairs pass the critical load (on validation/shear_thickening.yaml at
// 20 /s, 2 sub-steps per fluid step give f = 0.24 and mu = 0.65 where 8 and
// the explicit reference give f = 0.71, mu = 0.50), so the pipeline bounds
// the sub-step by contacts.friction_fraction of that interval over the
// frictional pairs. Without implicit_friction (or for a law that
// gives no response) the law is advanced explicitly at the sub-step's
// start, and its stable interval (sqrt(m_red / k_t) for a Luding spring)
// bounds the sub-step; with a medium coupled once per fluid step it is
// accurate only where the spring's period spans several fluid steps
// (PairPipeline::kAutoFrictionSubsteps).
//
// Stability: for one pair, m u' = -k x - R u, the step reads
// u_1 (m + R dt + k dt^2) = m u_0 - dt k x_0 with x_1 = x_0 + dt u_1; its
// amplification matrix has determinant 1 / (1 + a + b) and trace
// (2 + a) / (1 + a + b) (a = R dt / m, b = k dt^2 / m), so both eigenvalues
// lie inside the unit circle for every dt > 0 and tend to 0 as dt grows
// (L-stable); the same holds for the friction spring in stick (x the
// spring's stretch, R the shear resistance and dashpot). Solving the
// network as one system, rather than each pair as if alone, keeps this for
// a body pressed by many stiff contacts at once, where a pair-by-pair update
// overshoots. The step is first order in dt; the sub-steps resolve the
// motion (no gap closes by more than contacts.gap_fraction of itself), not
// the stiffness of lubrication, the repulsion layer or the friction spring.
#include <Eigen/Core>
#include <span>
#include <vector>

#include "framework/bodies/Bodies.hpp"

namespace oobleck {
class StateArchive;
}

namespace oobleck::contacts {

class ContactStore;

class ImplicitNetwork {
 public:
  /// One pair's row of J and its coefficients.
  struct Link {
    int body_i = 0, body_j = 0;
    Eigen::Vector3d normal = Eigen::Vector3d::UnitX();
    Eigen::Vector3d arm_i = Eigen::Vector3d::Zero();  // body i's centre to the contact point [dx]
    Eigen::Vector3d arm_j = Eigen::Vector3d::Zero();  // body j's centre to the contact point [dx]
    double normal_coefficient = 0.0, tangential_coefficient = 0.0;
    double rotation_ii = 0.0, rotation_ij = 0.0, rotation_jj = 0.0;
  };
  struct Result {
    int iterations = 0;
    bool converged = true;
  };

  /// Sizes the links to the pairs and the vectors to the bodies (no
  /// allocation once they have reached their largest sizes).
  void resize(std::size_t pairs, std::size_t bodies);
  std::span<Link> links() { return links_; }

  /// Solves (M + dt J^T C J) dV = rhs to a preconditioned residual below
  /// `tolerance` times the right-hand side's; rhs and dV are the linear and
  /// angular parts per body (prescribed bodies keep dV = 0). The iteration
  /// starts from `guess` times the last solve's dV (a warm start: over
  /// consecutive sub-steps dV ~ dt a changes little, so guess = dt / dt_last),
  /// or from zero when guess is 0; the tolerance stays relative to the
  /// right-hand side either way. `same_matrix`: the links and bodies are
  /// those of the last solve, whose preconditioner blocks are kept.
  Result solve(const bodies::Bodies& bodies, const ContactStore& store, double dt,
               std::span<const Eigen::Vector3d> rhs_linear, std::span<const Eigen::Vector3d> rhs_angular,
               double tolerance, int max_iterations, double guess, bool same_matrix);
  /// Saves or restores the last solve's dV, the next warm start (checkpoints).
  void archive(StateArchive& archive);
  std::span<const Eigen::Vector3d> linear() const { return dv_linear_; }
  std::span<const Eigen::Vector3d> angular() const { return dv_angular_; }
  /// Space-frame inertia tensors of the last solve.
  std::span<const Eigen::Matrix3d> world_inertia() const { return inertia_; }

 private:
  /// Pair forces f = -C_p J_p x of a trial velocity change x, and the torques
  /// a_i x f and -a_j x f with the rotation torques on i and j.
  void pair_forces(std::span<const Eigen::Vector3d> x_linear, std::span<const Eigen::Vector3d> x_angular);
  /// y = (M + dt J^T C J) x, from the pair forces of x.
  void apply(const bodies::Bodies& bodies, const ContactStore& store, double dt,
             std::span<const Eigen::Vector3d> x_linear, std::span<const Eigen::Vector3d> x_angular);
  /// The preconditioner's blocks, inverted.
  void factor_blocks(const bodies::Bodies& bodies, const ContactStore& store, double dt);

  std::vector<Link> links_;
  std::vector<Eigen::Vector3d> pair_force_, pair_torque_i_, pair_torque_j_;
  std::vector<Eigen::Matrix3d> inertia_, block_linear_, block_angular_;  // per body
  std::vector<Eigen::Vector3d> dv_linear_, dv_angular_, r_linear_, r_angular_, z_linear_, z_angular_,
      p_linear_, p_angular_, y_linear_, y_angular_;
  std::vector<double> partial_, product_partial_;  // per block of bodies: r . z and p . A p

};

}  // namespace oobleck::contacts
