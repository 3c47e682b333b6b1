#include "framework/core/Units.hpp"

#include <algorithm>
#include <array>
#include <sstream>
#include <stdexcept>

#include "framework/core/ConfigNode.hpp"
#include "framework/core/Error.hpp"
#include "framework/core/Schema.hpp"

namespace oobleck {

const Schema& Units::schema() {
  static const Schema s = [] {
    Schema s("Lattice units and their link to SI. Without dx the scenario is in lattice units.");
    s.real("dx", dim::length,
           "lattice spacing; setting it makes the scenario SI (every dimensional key then needs a unit)")
        .si_only()
        .above(0);
    s.real("tau", dim::none,
           "BGK/TRT relaxation time (symmetric rate 1/tau); fixes the lattice viscosity (tau - 1/2)/3")
        .fallback("1.0")
        .above(0.5);
    s.real("mach_limit", dim::none, "warn when the largest expected fluid speed exceeds this Mach number")
        .fallback("0.1")
        .above(0);
    return s;
  }();
  return s;
}

const Schema& Units::fluid_schema() {
  static const Schema s = [] {
    Schema s("The suspending fluid (SI scenarios only; in lattice units its viscosity follows from units.tau).");
    s.real("viscosity", dim::dynamic_viscosity, "dynamic viscosity eta_f").si_only().above(0).fallback("1.002e-3 Pa s");
    s.real("density", dim::density, "density rho_f").si_only().above(0).fallback("1000 kg/m^3");
    return s;
  }();
  return s;
}

Units Units::from_config(const ConfigNode& units, const ConfigNode& fluid) {
  const double tau = units.real("tau");
  Units u;
  if (units.given("dx")) {
    u = physical(units.quantity("dx").value, tau, fluid.quantity("viscosity").value, fluid.quantity("density").value);
    // Conversions raise the scales to small powers: keep them far from under- and overflow.
    const std::pair<const char*, double> scales[] = {{"time step dt", u.dt_},
                                                     {"cell mass density dx^3", u.density_ * u.dx_ * u.dx_ * u.dx_}};
    for (const auto& [what, scale] : scales)
      if (!(scale > 1e-100 && scale < 1e100)) {
        std::ostringstream m;
        m << "the lattice " << what << " = " << scale
          << " (SI) that units.dx, units.tau, fluid.viscosity and fluid.density give is outside 1e-100 to 1e100; "
             "no fluid has such a viscosity or density: check their values and units.";
        throw InputError(m.str());
      }
  } else {
    for (const char* key : {"viscosity", "density"})
      if (fluid.given(key))
        fluid.fail(key,
                   "is set, but this scenario is in lattice units (units.dx is not set), where the fluid density "
                   "is 1 and the viscosity follows from units.tau; set units.dx or remove fluid." +
                       std::string(key));
    u = lattice(tau);
  }
  u.mach_limit_ = units.real("mach_limit");
  return u;
}

Units Units::lattice(double tau) {
  Units u;
  u.tau_ = tau;
  return u;
}

Units Units::physical(double dx, double tau, double viscosity, double density) {
  Units u;
  u.physical_ = true;
  u.dx_ = dx;
  u.tau_ = tau;
  u.density_ = density;
  u.dt_ = u.viscosity_lattice() * dx * dx / (viscosity / density);
  return u;
}

namespace {
/// x^n for the small integer exponents of a dimension: cheap on the output's per-value path.
double integer_power(double x, int n) {
  double r = 1.0;
  for (int i = 0; i < (n < 0 ? -n : n); ++i) r *= x;
  return n < 0 ? 1.0 / r : r;
}
}  // namespace

double Units::scale(Dimension d) const {
  const double mass_unit = density_ * dx_ * dx_ * dx_;
  const double plain = integer_power(dx_, d.length) * integer_power(mass_unit, d.mass) * integer_power(dt_, d.time);
  return stokes_rescaled() ? plain / integer_power(stokes_scale_, stokes_exponent(d)) : plain;
}

void Units::set_stokes_scale(double s) {
  if (!(s >= 1.0)) throw std::logic_error("Units::set_stokes_scale: the scale must be >= 1");
  stokes_scale_ = s;
  rescaled_keys_.clear();
}

int Units::stokes_exponent(Dimension d) {
  if (d.time == 0) return 0;  // lengths, volumes and the inertial quantities mass and density
  struct Frame {
    Dimension d;
    int exponent;
  };
  static const std::array<Frame, 13> frame{{{dim::time, -1},
                                            {dim::rate, 1},
                                            {dim::velocity, 1},
                                            {dim::acceleration, 1},  // a body force per unscaled mass
                                            {{1, 1, -1}, 1},         // momentum, of an unscaled mass
                                            {dim::force, 1},
                                            {dim::energy, 1},
                                            {dim::stress, 1},
                                            {dim::stiffness, 1},
                                            {dim::force_density, 1},
                                            {dim::dynamic_viscosity, 0},
                                            {dim::kinematic_viscosity, 0},
                                            {dim::damping, 0}}};
  for (const auto& f : frame)
    if (f.d == d) return f.exponent;
  throw InputError("Stokes rescaling (run.max_steps): a quantity of dimension " + d.describe() +
                   " has no meaning in the Stokes frame; run without run.max_steps.");
}

void Units::note_rescaled(const std::string& key, Dimension d) const {
  if (!stokes_rescaled()) return;
  const int k = stokes_exponent(d);
  if (k == 0) return;
  const std::string line = key + (k > 0 ? " (x s)" : " (/ s)");
  if (std::find(rescaled_keys_.begin(), rescaled_keys_.end(), line) == rescaled_keys_.end())
    rescaled_keys_.push_back(line);
}

std::string Units::label(Dimension d) const { return physical_ ? d.si() : std::string("lattice"); }

void Units::report(std::string name, double value, std::optional<double> limit, std::string meaning) {
  for (auto& g : groups_)
    if (g.name == name) {
      g = {std::move(name), value, limit, std::move(meaning)};
      return;
    }
  groups_.push_back({std::move(name), value, limit, std::move(meaning)});
}

const DimensionlessGroup* Units::group(std::string_view name) const {
  for (const auto& g : groups_)
    if (g.name == name) return &g;
  return nullptr;
}

std::string Units::describe() const {
  std::ostringstream s;
  s.precision(4);
  if (physical_)
    s << "  dx = " << dx_ << " m, dt = " << dt_ << " s, tau = " << tau_ << ", viscosity = " << viscosity_lattice()
      << " dx^2/dt (lattice), fluid density = " << density_ << " kg/m^3\n";
  else
    s << "  lattice units: dx = dt = 1, density 1, tau = " << tau_ << ", viscosity = " << viscosity_lattice() << "\n";
  if (stokes_rescaled()) {
    s << "  Stokes rescaling: runs s = " << stokes_scale_
      << " times faster than the physical system (run.max_steps); rates, velocities and force scales x s, times "
         "/ s, outputs converted back. Inertia is not rescaled: Re_p and St below are the simulated ones.\n";
    if (!rescaled_keys_.empty()) {
      s << "  rescaled keys:";
      for (const auto& k : rescaled_keys_) s << " " << k << ";";
      s << "\n";
    }
  }
  for (const auto& g : groups_) {
    s << "  " << g.name << " = " << g.value << "  (" << g.meaning;
    if (g.limit) s << "; limit " << *g.limit;
    s << ")" << (g.exceeded() ? "  WARNING: above its limit" : "") << "\n";
  }
  return s.str();
}

}  // namespace oobleck
