#include "framework/contacts/ImplicitNetwork.hpp"

#include <algorithm>
#include <cmath>

#include "framework/contacts/ContactStore.hpp"
#include "framework/core/StateArchive.hpp"

namespace oobleck::contacts {
namespace {

using Vectors = std::span<const Eigen::Vector3d>;

/// Bodies per block of the dot products: blocks are summed in order, so the
/// result does not depend on the thread count.
constexpr std::ptrdiff_t kBlock = 64;

/// Sum of per-block partial sums, in block order (the same on every thread
/// and for every thread count).
double ordered_sum(const std::vector<double>& partial) {
  double sum = 0.0;
  for (const double v : partial) sum += v;
  return sum;
}

}  // namespace

void ImplicitNetwork::archive(StateArchive& a) {
  a.vector("implicit.last_velocity_change", dv_linear_);
  a.vector("implicit.last_angular_velocity_change", dv_angular_);
}

void ImplicitNetwork::resize(std::size_t pairs, std::size_t bodies) {
  links_.resize(pairs);
  for (auto* v : {&pair_force_, &pair_torque_i_, &pair_torque_j_}) v->resize(pairs);
  for (auto* v : {&inertia_, &block_linear_, &block_angular_}) v->resize(bodies);
  for (auto* v : {&dv_linear_, &dv_angular_, &r_linear_, &r_angular_, &z_linear_, &z_angular_, &p_linear_,
                  &p_angular_, &y_linear_, &y_angular_})
    v->resize(bodies);
}

void ImplicitNetwork::pair_forces(Vectors x_linear, Vectors x_angular) {
  const auto n = static_cast<std::ptrdiff_t>(links_.size());
#pragma omp for schedule(static)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const Link& l = links_[static_cast<std::size_t>(k)];
    const auto i = static_cast<std::size_t>(l.body_i), j = static_cast<std::size_t>(l.body_j);
    const Eigen::Vector3d w =
        x_linear[i] + x_angular[i].cross(l.arm_i) - x_linear[j] - x_angular[j].cross(l.arm_j);
    const Eigen::Vector3d f =
        -(l.tangential_coefficient * w + (l.normal_coefficient - l.tangential_coefficient) * l.normal.dot(w) * l.normal);
    const Eigen::Vector3d wi = x_angular[i] - l.normal.dot(x_angular[i]) * l.normal;
    const Eigen::Vector3d wj = x_angular[j] - l.normal.dot(x_angular[j]) * l.normal;
    pair_force_[static_cast<std::size_t>(k)] = f;
    pair_torque_i_[static_cast<std::size_t>(k)] = l.arm_i.cross(f) - (l.rotation_ii * wi + l.rotation_ij * wj);
    pair_torque_j_[static_cast<std::size_t>(k)] = -l.arm_j.cross(f) - (l.rotation_ij * wi + l.rotation_jj * wj);
  }
}

void ImplicitNetwork::apply(const bodies::Bodies& b, const ContactStore& store, double dt, Vectors x_linear,
                            Vectors x_angular) {
  pair_forces(x_linear, x_angular);
  const auto bodies_count = static_cast<std::ptrdiff_t>(b.size());
  const std::ptrdiff_t blocks = (bodies_count + kBlock - 1) / kBlock;
  // y = (M + dt J^T C J) x body by body, and each block's x . y
#pragma omp for schedule(static)
  for (std::ptrdiff_t block = 0; block < blocks; ++block) {
    double xy = 0.0;
    for (std::ptrdiff_t body = block * kBlock; body < std::min(bodies_count, (block + 1) * kBlock); ++body) {
      const auto bb = static_cast<std::size_t>(body);
      if (b.prescribed[bb]) {
        y_linear_[bb] = x_linear[bb];
        y_angular_[bb] = x_angular[bb];
        continue;
      }
      Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
      for (int s = b.first_sphere[bb]; s < b.first_sphere[bb] + b.number_of_spheres[bb]; ++s)
        for (int e = store.sphere_offset[static_cast<std::size_t>(s)];
             e < store.sphere_offset[static_cast<std::size_t>(s) + 1]; ++e) {
          const int entry = store.sphere_pairs[static_cast<std::size_t>(e)];
          const auto p = static_cast<std::size_t>(entry >> 1);
          if ((entry & 1) == 0) {
            force += pair_force_[p];
            torque += pair_torque_i_[p];
          } else {
            force -= pair_force_[p];
            torque += pair_torque_j_[p];
          }
        }
      y_linear_[bb] = b.mass[bb] * x_linear[bb] - dt * force;
      y_angular_[bb] = inertia_[bb] * x_angular[bb] - dt * torque;
      xy += x_linear[bb].dot(y_linear_[bb]) + x_angular[bb].dot(y_angular_[bb]);
    }
    product_partial_[static_cast<std::size_t>(block)] = xy;
  }
}

void ImplicitNetwork::factor_blocks(const bodies::Bodies& b, const ContactStore& store, double dt) {
  const auto bodies_count = static_cast<std::ptrdiff_t>(b.size());
#pragma omp for schedule(static)
  for (std::ptrdiff_t body = 0; body < bodies_count; ++body) {
    const auto bb = static_cast<std::size_t>(body);
    const Eigen::Matrix3d R = b.orientation[bb].toRotationMatrix();
    inertia_[bb] = R * b.inertia[bb].asDiagonal() * R.transpose();
    if (b.prescribed[bb]) {
      block_linear_[bb].setIdentity();
      block_angular_[bb].setIdentity();
      continue;
    }
    // With C = c_t I + (c_n - c_t) n n^T and A = [a]_x: A^T A = |a|^2 I - a a^T
    // and A^T n = -(a x n), so A^T C A = c_t (|a|^2 I - a a^T) + (c_n - c_t) m m^T, m = a x n.
    double isotropic_linear = 0.0, isotropic_angular = 0.0;
    Eigen::Matrix3d linear = Eigen::Matrix3d::Zero(), angular = Eigen::Matrix3d::Zero();
    for (int s = b.first_sphere[bb]; s < b.first_sphere[bb] + b.number_of_spheres[bb]; ++s)
      for (int e = store.sphere_offset[static_cast<std::size_t>(s)];
           e < store.sphere_offset[static_cast<std::size_t>(s) + 1]; ++e) {
        const int entry = store.sphere_pairs[static_cast<std::size_t>(e)];
        const Link& l = links_[static_cast<std::size_t>(entry >> 1)];
        const bool as_i = (entry & 1) == 0;
        const Eigen::Vector3d& a = as_i ? l.arm_i : l.arm_j;
        const Eigen::Vector3d m = a.cross(l.normal);
        const double ct = l.tangential_coefficient, excess = l.normal_coefficient - ct;
        const double r = as_i ? l.rotation_ii : l.rotation_jj;
        isotropic_linear += ct;
        isotropic_angular += ct * a.squaredNorm() + r;
        linear.noalias() += excess * l.normal * l.normal.transpose();
        angular.noalias() += excess * m * m.transpose() - ct * a * a.transpose() - r * l.normal * l.normal.transpose();
      }
    linear = dt * linear;
    linear.diagonal().array() += b.mass[bb] + dt * isotropic_linear;
    angular = inertia_[bb] + dt * angular;
    angular.diagonal().array() += dt * isotropic_angular;
    block_linear_[bb] = linear.inverse();
    block_angular_[bb] = angular.inverse();
  }
}

ImplicitNetwork::Result ImplicitNetwork::solve(const bodies::Bodies& b, const ContactStore& store, double dt,
                                               Vectors rhs_linear, Vectors rhs_angular, double tolerance,
                                               int max_iterations, double guess, bool same_matrix) {
  const auto n = static_cast<std::ptrdiff_t>(b.size());
  const std::ptrdiff_t blocks = (n + kBlock - 1) / kBlock;
  partial_.resize(static_cast<std::size_t>(blocks));
  product_partial_.resize(static_cast<std::size_t>(blocks));
  const bool warm = guess != 0.0;
  Result result;
  // One team for the whole solve: every loop is shared out in it, the
  // scalars (alpha, beta, the residual) are summed from per-block parts in
  // block order by every thread alike, and a barrier ends each loop. The
  // products' parts (p . A p) have an array of their own, so that each
  // array is read by all before a later loop, behind a barrier, writes it.
#pragma omp parallel
  {
    if (!same_matrix) factor_blocks(b, store, dt);
      // x = guess dV_last (or 0), r = b, each block's b . P b
#pragma omp for schedule(static)
    for (std::ptrdiff_t block = 0; block < blocks; ++block) {
      double bb = 0.0;
      for (std::ptrdiff_t k = block * kBlock; k < std::min(n, (block + 1) * kBlock); ++k) {
        const auto u = static_cast<std::size_t>(k);
        const bool free = !b.prescribed[u];
        dv_linear_[u] = warm && free ? Eigen::Vector3d(guess * dv_linear_[u]) : Eigen::Vector3d::Zero();
        dv_angular_[u] = warm && free ? Eigen::Vector3d(guess * dv_angular_[u]) : Eigen::Vector3d::Zero();
        r_linear_[u] = free ? rhs_linear[u] : Eigen::Vector3d::Zero();
        r_angular_[u] = free ? rhs_angular[u] : Eigen::Vector3d::Zero();
        z_linear_[u] = block_linear_[u] * r_linear_[u];
        z_angular_[u] = block_angular_[u] * r_angular_[u];
        bb += r_linear_[u].dot(z_linear_[u]) + r_angular_[u].dot(z_angular_[u]);
      }
      partial_[static_cast<std::size_t>(block)] = bb;
    }
    const double goal = tolerance * tolerance * ordered_sum(partial_);
#pragma omp barrier  // goal read by all before partial_ changes
    if (warm) apply(b, store, dt, dv_linear_, dv_angular_);
    // warm: r = b - A x, z = P r; then p = z, and each block's r . z
#pragma omp for schedule(static)
    for (std::ptrdiff_t block = 0; block < blocks; ++block) {
      double rz = 0.0;
      for (std::ptrdiff_t k = block * kBlock; k < std::min(n, (block + 1) * kBlock); ++k) {
        const auto u = static_cast<std::size_t>(k);
        if (warm && !b.prescribed[u]) {
          r_linear_[u] -= y_linear_[u], r_angular_[u] -= y_angular_[u];
          z_linear_[u] = block_linear_[u] * r_linear_[u];
          z_angular_[u] = block_angular_[u] * r_angular_[u];
        }
        p_linear_[u] = z_linear_[u];
        p_angular_[u] = z_angular_[u];
        rz += r_linear_[u].dot(z_linear_[u]) + r_angular_[u].dot(z_angular_[u]);
      }
      partial_[static_cast<std::size_t>(block)] = rz;
    }
    double rz = ordered_sum(partial_);
    int iterations = 0;
    bool converged = warm ? !(rz > goal) : !(rz > 0.0);
    while (!converged && iterations < max_iterations) {
      ++iterations;
      apply(b, store, dt, p_linear_, p_angular_);
      const double alpha = rz / ordered_sum(product_partial_);
#pragma omp for schedule(static)
      for (std::ptrdiff_t block = 0; block < blocks; ++block) {
        double next = 0.0;
        for (std::ptrdiff_t k = block * kBlock; k < std::min(n, (block + 1) * kBlock); ++k) {
          const auto u = static_cast<std::size_t>(k);
          dv_linear_[u] += alpha * p_linear_[u];
          dv_angular_[u] += alpha * p_angular_[u];
          r_linear_[u] -= alpha * y_linear_[u];
          r_angular_[u] -= alpha * y_angular_[u];
          z_linear_[u] = block_linear_[u] * r_linear_[u];
          z_angular_[u] = block_angular_[u] * r_angular_[u];
          next += r_linear_[u].dot(z_linear_[u]) + r_angular_[u].dot(z_angular_[u]);
        }
        partial_[static_cast<std::size_t>(block)] = next;
      }
      const double rz_next = ordered_sum(partial_);
      if (rz_next <= goal) {
        converged = true;
        break;
      }
      const double beta = rz_next / rz;
      rz = rz_next;
#pragma omp for schedule(static)
      for (std::ptrdiff_t k = 0; k < n; ++k) {
        const auto u = static_cast<std::size_t>(k);
        p_linear_[u] = z_linear_[u] + beta * p_linear_[u];
        p_angular_[u] = z_angular_[u] + beta * p_angular_[u];
      }
    }
#pragma omp single
    {
      result.iterations = iterations;
      result.converged = converged;
    }
  }
  return result;
}

}  // namespace oobleck::contacts
