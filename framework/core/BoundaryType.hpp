#pragma once
// What the box does at a pair of opposite faces (domain.boundary.<axis>), as
// its geometry sees it: whether bodies, pairs and fields continue through
// them into the box's periodic image, whether that image slides in x with
// the imposed shear (Lees & Edwards 1972), and how fast the faces move.
// Boundary types register by name (boundaries/<name>/, with the fluid's halo
// rule for them, fluid/HaloRule.hpp); the Domain holds one per axis.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace oobleck {

class ConfigNode;
class Domain;

class BoundaryType {
 public:
  virtual ~BoundaryType() = default;
  /// The name it was registered under.
  const std::string& name() const { return name_; }
  /// Bodies, pairs and fields continue through the faces into the periodic image.
  virtual bool periodic() const = 0;
  /// The image beyond the y faces is displaced by Domain::image_shift(t) and
  /// moves at Domain::image_velocity() in x.
  virtual bool sliding() const { return false; }
  /// The faces may carry domain.shear_rate (on y).
  virtual bool carries_shear() const { return false; }
  /// Velocity of the faces on `side` (0: low, 1: high) of `axis`.
  virtual Eigen::Vector3d face_velocity(const Domain&, int /*axis*/, int /*side*/) const {
    return Eigen::Vector3d::Zero();
  }
  /// Refuses a placement it cannot take, naming `key` of `faces` (the
  /// domain.boundary block); `domain` has every axis's type set.
  virtual void check(const Domain& /*domain*/, int /*axis*/, const ConfigNode& /*faces*/,
                     const std::string& /*key*/) const {}

 private:
  friend class BoundaryRegistry;
  std::string name_;
};

/// The table of boundary types by name, in the framework library so that the
/// host and the built-in types (an object library) see one.
class BoundaryRegistry {
 public:
  static BoundaryRegistry& instance();
  /// Adds a type under `name` (which becomes its name()); a second type
  /// under a taken name throws std::logic_error.
  void add(const std::string& name, std::unique_ptr<BoundaryType> type);
  /// The type registered as `name`, or nullptr.
  const BoundaryType* find(const std::string& name) const;
  std::vector<std::string> names() const;

 private:
  std::vector<std::unique_ptr<BoundaryType>> types_;
};

}  // namespace oobleck
