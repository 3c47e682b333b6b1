#pragma once
// Physical dimension of a quantity as exponents of length, mass and time.
// Every dimensional parameter and observable carries one, so that values are
// converted between SI and lattice units in one place (Units).
#include <string>

namespace oobleck {

struct Dimension {
  int length = 0;
  int mass = 0;
  int time = 0;

  constexpr bool operator==(const Dimension&) const = default;
  constexpr Dimension operator*(const Dimension& o) const { return {length + o.length, mass + o.mass, time + o.time}; }
  constexpr Dimension operator/(const Dimension& o) const { return {length - o.length, mass - o.mass, time - o.time}; }
  constexpr Dimension pow(int p) const { return {length * p, mass * p, time * p}; }
  constexpr bool dimensionless() const { return length == 0 && mass == 0 && time == 0; }

  /// SI spelling, e.g. "kg m^-1 s^-1"; "1" when dimensionless.
  std::string si() const;
  /// The everyday name and unit, e.g. "dynamic viscosity (Pa s)", or si() when unnamed.
  std::string describe() const;
};

namespace dim {
inline constexpr Dimension none{0, 0, 0};
inline constexpr Dimension length{1, 0, 0};
inline constexpr Dimension mass{0, 1, 0};
inline constexpr Dimension time{0, 0, 1};
inline constexpr Dimension velocity{1, 0, -1};
inline constexpr Dimension momentum{1, 1, -1};
inline constexpr Dimension acceleration{1, 0, -2};
inline constexpr Dimension rate{0, 0, -1};  // shear rate, frequency
inline constexpr Dimension density{-3, 1, 0};
inline constexpr Dimension force{1, 1, -2};
inline constexpr Dimension force_density{-2, 1, -2};  // N/m^3, a pressure gradient
inline constexpr Dimension stress{-1, 1, -2};         // Pa
inline constexpr Dimension energy{2, 1, -2};
inline constexpr Dimension dynamic_viscosity{-1, 1, -1};
inline constexpr Dimension kinematic_viscosity{2, 0, -1};
inline constexpr Dimension stiffness{0, 1, -2};  // N/m, a spring constant
inline constexpr Dimension damping{0, 1, -1};    // N s/m, a dashpot
}  // namespace dim

}  // namespace oobleck
