#pragma once
// The simulation box: cells per axis, what happens at each pair of faces,
// and the imposed shear. The box spans [0, n_a) lattice units along axis a.
// Shear is in x with its gradient along y: the imposed flow is
//   u_x(y) = shear_rate (y - L_y / 2),
// realised either by walls at y = 0 and y = L_y moving at -+ shear_rate L_y / 2,
// or by Lees-Edwards planes: the periodic image above moves at
// U = shear_rate L_y and is displaced by offset(t) = offset_0 + int_0^t U dt'
// (mod L_x) (Lees & Edwards 1972). What each pair of faces does is a
// registered BoundaryType (periodic, walls, lees_edwards; boundaries/).
// The rate is imposed (domain.shear_rate) or follows an imposed shear stress
// (domain.shear_stress, the shear control of framework/sim/ShearControl.hpp),
// which changes it between fluid steps through set_shear_rate(): the image's
// offset and the accumulated strain stay continuous across each change.
// Without a lattice the box's height L_y may follow an imposed particle
// pressure (domain.pressure, framework/sim/PressureControl.hpp): the box
// dilates at the rate d ln L_y / dt = dilation_rate, the imposed flow gains
// u_y = dilation_rate (y - L_y / 2), and the image above the y faces moves
// at dilation_rate L_y along y. set_height() keeps offset and strain
// continuous; the box then spans [0, L_y) along y, L_y no longer a whole
// number of cells.
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <optional>
#include <string>

#include "framework/core/BoundaryType.hpp"

namespace oobleck {

class ConfigNode;
class Schema;
class StateArchive;

class Domain {
 public:
  static const Schema& schema();
  /// From the validated `domain` block (lattice units). Throws InputError
  /// for combinations the schema cannot refuse (Lees-Edwards off the y axis, ...).
  /// `viscosity` (lattice units) gives an imposed stress's starting rate,
  /// shear_stress / viscosity, where domain.shear_rate does not.
  static Domain from_config(const ConfigNode& node, double viscosity);

  /// `boundaries`: registered BoundaryType names per axis (std::invalid_argument if one is not).
  Domain(std::array<int, 3> cells, const std::array<std::string, 3>& boundaries, double shear_rate,
         double offset0 = 0.0);

  const std::array<int, 3>& cells() const { return cells_; }
  /// What the faces normal to `axis` do.
  const BoundaryType& face(int axis) const { return *faces_[static_cast<std::size_t>(axis)]; }
  /// The box's extent: the cells, or along y the height an imposed pressure set.
  const Eigen::Vector3d& length() const { return length_; }
  double volume() const { return length().prod(); }

  /// The shear rate of the fluid step being run.
  double shear_rate() const { return shear_rate_; }
  bool sheared() const { return shear_rate_ != 0.0; }
  /// The imposed shear stress sigma_xy the rate follows, when it is imposed (lattice units).
  const std::optional<double>& imposed_stress() const { return imposed_stress_; }
  /// domain.sigma_tilde: the imposed stress over the onset stress sigma_0,
  /// whose imposed_stress() is NaN until set_onset_stress() gives sigma_0.
  const std::optional<double>& reduced_stress() const { return reduced_stress_; }
  void set_onset_stress(double sigma_0);
  /// The imposed particle pressure the box's height follows, when it is imposed (lattice units).
  const std::optional<double>& imposed_pressure() const { return imposed_pressure_; }
  /// Sets the shear rate from lattice time `time` on (the shear control):
  /// the offset and the strain accumulated up to `time` are kept.
  void set_shear_rate(double rate, double time);
  /// Sets the box's height L_y from lattice time `time` on (the pressure
  /// control; no lattice): the offset and the strain up to `time` are kept.
  void set_height(double height, double time);
  /// Accumulated strain int_0^t |shear_rate| dt' at lattice time t >= the last change.
  double strain(double time) const { return strain_at_change_ + std::abs(shear_rate_) * (time - changed_at_); }
  /// Imposed streamwise velocity at height y.
  double shear_velocity(double y) const { return shear_rate_ * (y - 0.5 * length_.y()); }
  /// d ln L_y / dt, the box's dilation (zero unless a pressure is imposed).
  double dilation_rate() const { return dilation_rate_; }
  void set_dilation_rate(double rate) { dilation_rate_ = rate; }
  /// The imposed flow at x: the shear along x and the dilation along y.
  Eigen::Vector3d imposed_flow(const Eigen::Vector3d& x) const {
    return {shear_velocity(x.y()), dilation_rate_ * (x.y() - 0.5 * length_.y()), 0.0};
  }
  /// Velocity of the low (side 0) or high (side 1) face of `axis`.
  Eigen::Vector3d face_velocity(int axis, int side) const { return face(axis).face_velocity(*this, axis, side); }
  /// x velocity U of the image above the y faces relative to the box (0 unless they slide).
  double image_velocity() const { return face(1).sliding() ? shear_rate_ * length_.y() : 0.0; }
  /// x displacement of the image above the y faces at lattice time t, in [0, L_x) (0 unless they slide).
  double image_shift(double time) const;
  /// Puts a point that left the box back into it through its periodic faces.
  /// Through sliding y faces (top, y >= L_y) it reappears at y - L_y,
  /// x - offset(t), and `velocity` drops by U e_x (the reverse through the
  /// bottom), and by dilation_rate L_y e_y: the velocity relative to the
  /// imposed flow is continuous.
  void wrap(Eigen::Vector3d& position, Eigen::Vector3d& velocity, double time) const;
  /// Nearest-image separation b - a. `image_velocity` receives what must be
  /// added to b's velocity for the image used (+-U e_x across sliding y
  /// faces, +-dilation_rate L_y e_y across periodic ones, else zero).
  Eigen::Vector3d separation(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double time,
                             Eigen::Vector3d* image_velocity = nullptr) const;

  /// Largest speed of the imposed flow, for the Mach number.
  double max_shear_speed() const { return 0.5 * std::abs(shear_rate_) * length_.y(); }

  /// Saves or restores the shear's history: the rate, when it last changed,
  /// and the offset and strain then, and the height (checkpoints).
  void archive(StateArchive& archive);

  std::string describe() const;

 private:
  std::array<int, 3> cells_;
  Eigen::Vector3d length_;
  std::array<const BoundaryType*, 3> faces_;
  double shear_rate_;
  double offset_at_change_;  // image shift at lattice time changed_at_, before the mod L_x
  double changed_at_ = 0.0;
  double strain_at_change_ = 0.0;
  double dilation_rate_ = 0.0;
  std::optional<double> imposed_stress_;
  std::optional<double> imposed_pressure_;
  std::optional<double> reduced_stress_;
};

}  // namespace oobleck
