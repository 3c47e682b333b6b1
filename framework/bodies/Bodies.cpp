#include "framework/bodies/Bodies.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <numbers>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "framework/core/StateArchive.hpp"

namespace oobleck::bodies {

void Bodies::check_restored(const StateArchive& a) const {
  const std::size_t n = id.size(), spheres = body.size();
  using Sizes = std::initializer_list<std::pair<std::string_view, std::size_t>>;
  for (const auto& [name, size] : Sizes{{"position", position.size()},
                                        {"orientation", orientation.size()},
                                        {"velocity", velocity.size()},
                                        {"angular_momentum", angular_momentum.size()},
                                        {"angular_velocity", angular_velocity.size()},
                                        {"force_fluid", force_fluid.size()},
                                        {"torque_fluid", torque_fluid.size()},
                                        {"moment_fluid", moment_fluid.size()},
                                        {"force", force.size()},
                                        {"torque", torque.size()},
                                        {"force_external", force_external.size()},
                                        {"mass", mass.size()},
                                        {"inertia", inertia.size()},
                                        {"prescribed", prescribed.size()},
                                        {"first_sphere", first_sphere.size()},
                                        {"number_of_spheres", number_of_spheres.size()},
                                        {"volume", volume.size()}})
    if (size != n) a.refuse(name, "holds ", size, " entries for ", n, " bodies");
  for (const auto& [name, size] :
       Sizes{{"offset", offset.size()}, {"radius", radius.size()}, {"sphere_position", sphere_position.size()}})
    if (size != spheres) a.refuse(name, "holds ", size, " entries for ", spheres, " spheres");
  std::size_t next = 0;  // the bodies' spheres are consecutive and in body order
  for (std::size_t b = 0; b < n; ++b) {
    if (first_sphere[b] < 0 || static_cast<std::size_t>(first_sphere[b]) != next)
      a.refuse("first_sphere", "[", b, "] = ", first_sphere[b], " where body ", b, "'s spheres start at ", next);
    if (number_of_spheres[b] < 1 || static_cast<std::size_t>(number_of_spheres[b]) > spheres - next)
      a.refuse("number_of_spheres", "[", b, "] = ", number_of_spheres[b], " with ", spheres - next, " spheres left");
    for (std::size_t s = next; s < next + static_cast<std::size_t>(number_of_spheres[b]); ++s)
      if (body[s] != static_cast<int>(b)) a.refuse("body", "[", s, "] = ", body[s], " for a sphere of body ", b);
    if (!prescribed[b] && !(mass[b] > 0.0 && std::isfinite(mass[b])))
      a.refuse("mass", "[", b, "] = ", mass[b], ", not a positive finite mass");
    next += static_cast<std::size_t>(number_of_spheres[b]);
  }
  if (next != spheres) a.refuse("body", "lists ", spheres, " spheres, the bodies ", next);
}

void Bodies::archive(StateArchive& a) {
  a.scope("bodies.");
  a.vector("id", id);
  a.vector("position", position);
  a.vector("orientation", orientation);
  a.vector("velocity", velocity);
  a.vector("angular_momentum", angular_momentum);
  a.vector("angular_velocity", angular_velocity);
  a.vector("force_fluid", force_fluid);
  a.vector("torque_fluid", torque_fluid);
  a.vector("moment_fluid", moment_fluid);
  a.vector("force", force);
  a.vector("torque", torque);
  a.vector("force_external", force_external);
  a.vector("mass", mass);
  a.vector("inertia", inertia);
  a.vector("prescribed", prescribed);
  a.vector("first_sphere", first_sphere);
  a.vector("number_of_spheres", number_of_spheres);
  a.vector("volume", volume);
  a.vector("body", body);
  a.vector("offset", offset);
  a.vector("radius", radius);
  a.vector("sphere_position", sphere_position);
  a.value("next_id", next_id_);
  if (a.loading()) check_restored(a);
  a.scope("");
}

int Bodies::add(const Shape& shape, double density, const BodyState& s) {
  const int b = static_cast<int>(size());
  id.push_back(next_id_++);
  position.push_back(s.position);
  orientation.push_back(s.orientation.normalized());
  velocity.push_back(s.velocity);
  angular_momentum.push_back(Eigen::Vector3d::Zero());
  angular_velocity.push_back(s.angular_velocity);
  force_fluid.push_back(Eigen::Vector3d::Zero());
  torque_fluid.push_back(Eigen::Vector3d::Zero());
  moment_fluid.push_back(Eigen::Matrix3d::Zero());
  force.push_back(Eigen::Vector3d::Zero());
  force_external.push_back(Eigen::Vector3d::Zero());
  torque.push_back(Eigen::Vector3d::Zero());
  mass.push_back(density * shape.volume);
  inertia.push_back(density * shape.inertia);
  prescribed.push_back(s.prescribed ? 1 : 0);
  volume.push_back(shape.volume);
  first_sphere.push_back(static_cast<int>(sphere_count()));
  number_of_spheres.push_back(static_cast<int>(shape.radii.size()));
  for (std::size_t i = 0; i < shape.radii.size(); ++i) {
    body.push_back(b);
    offset.push_back(shape.offsets[i]);
    radius.push_back(shape.radii[i]);
    sphere_position.push_back(s.position + orientation.back() * shape.offsets[i]);
  }
  set_angular_velocity(b, s.angular_velocity);
  return b;
}

namespace {

template <class T>
void permute(std::vector<T>& values, const std::vector<std::size_t>& order) {
  std::vector<T> sorted;
  sorted.reserve(values.size());
  for (const std::size_t i : order) sorted.push_back(values[i]);
  values = std::move(sorted);
}

}  // namespace

void Bodies::reorder(const std::vector<std::size_t>& order) {
  std::vector<std::uint8_t> named(size(), 0);
  const auto once = [&](std::size_t b) { return b < size() && named[b]++ == 0; };
  if (order.size() != size() || !std::all_of(order.begin(), order.end(), once))
    throw std::invalid_argument("Bodies::reorder: the order must name every body once");
  std::vector<int> spheres_body, spheres_first;
  std::vector<Eigen::Vector3d> spheres_offset, spheres_position;
  std::vector<double> spheres_radius;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t b = order[k];
    spheres_first.push_back(static_cast<int>(spheres_body.size()));
    for (int s = first_sphere[b]; s < first_sphere[b] + number_of_spheres[b]; ++s) {
      const auto u = static_cast<std::size_t>(s);
      spheres_body.push_back(static_cast<int>(k));
      spheres_offset.push_back(offset[u]);
      spheres_radius.push_back(radius[u]);
      spheres_position.push_back(sphere_position[u]);
    }
  }
  permute(id, order), permute(position, order), permute(orientation, order), permute(velocity, order);
  permute(angular_momentum, order), permute(angular_velocity, order), permute(force_fluid, order);
  permute(torque_fluid, order), permute(moment_fluid, order), permute(force, order), permute(torque, order);
  permute(force_external, order), permute(mass, order), permute(inertia, order), permute(prescribed, order);
  permute(number_of_spheres, order), permute(volume, order);
  first_sphere = std::move(spheres_first);
  body = std::move(spheres_body);
  offset = std::move(spheres_offset);
  radius = std::move(spheres_radius);
  sphere_position = std::move(spheres_position);
}

void Bodies::update_sphere_positions() {
  const auto n = static_cast<std::ptrdiff_t>(sphere_count());
#pragma omp parallel for schedule(static) if (n > 512)
  for (std::ptrdiff_t s = 0; s < n; ++s) {
    const auto b = static_cast<std::size_t>(body[static_cast<std::size_t>(s)]);
    sphere_position[static_cast<std::size_t>(s)] = position[b] + orientation[b] * offset[static_cast<std::size_t>(s)];
  }
}

void Bodies::update_angular_velocity(int b) {
  const auto i = static_cast<std::size_t>(b);
  const Eigen::Matrix3d R = orientation[i].toRotationMatrix();
  angular_velocity[i] = R * (R.transpose() * angular_momentum[i]).cwiseQuotient(inertia[i]);
}

void Bodies::set_angular_velocity(int b, const Eigen::Vector3d& omega) {
  const auto i = static_cast<std::size_t>(b);
  const Eigen::Matrix3d R = orientation[i].toRotationMatrix();
  angular_velocity[i] = omega;
  angular_momentum[i] = R * inertia[i].cwiseProduct(R.transpose() * omega);
}

double Bodies::equivalent_radius(int b) const {
  return std::cbrt(3.0 * volume[static_cast<std::size_t>(b)] / (4.0 * std::numbers::pi));
}

double Bodies::mean_equivalent_radius() const {
  double sum = 0.0;
  for (std::size_t b = 0; b < size(); ++b) sum += equivalent_radius(static_cast<int>(b));
  return empty() ? 0.0 : sum / static_cast<double>(size());
}

void Bodies::scale(int b, double factor) {
  const auto i = static_cast<std::size_t>(b);
  const double f3 = factor * factor * factor;
  for (int s = first_sphere[i]; s < first_sphere[i] + number_of_spheres[i]; ++s) {
    radius[static_cast<std::size_t>(s)] *= factor;
    offset[static_cast<std::size_t>(s)] *= factor;
  }
  volume[i] *= f3;
  mass[i] *= f3;
  inertia[i] *= f3 * factor * factor;
  angular_momentum[i] *= f3 * factor * factor;
  const Eigen::Matrix3d R = orientation[i].toRotationMatrix();
  for (int s = first_sphere[i]; s < first_sphere[i] + number_of_spheres[i]; ++s)
    sphere_position[static_cast<std::size_t>(s)] = position[i] + R * offset[static_cast<std::size_t>(s)];
}

void Bodies::clear_loads() {
  for (auto& f : force) f.setZero();
  for (auto& t : torque) t.setZero();
}

double Bodies::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t b = 0; b < size(); ++b)
    e += 0.5 * mass[b] * velocity[b].squaredNorm() + 0.5 * angular_velocity[b].dot(angular_momentum[b]);
  return e;
}

Eigen::Vector3d Bodies::momentum() const {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (std::size_t b = 0; b < size(); ++b) p += mass[b] * velocity[b];
  return p;
}

}  // namespace oobleck::bodies
