#include "modules/fluid_lbm/FluidLBM.hpp"

#include <cmath>
#include <sstream>

#include "framework/core/ConfigNode.hpp"
#include "framework/core/Memory.hpp"
#include "framework/core/Registry.hpp"
#include "framework/fluid/Fields.hpp"
#include "framework/fluid/StreamCollide.hpp"
#include "framework/sim/Simulation.hpp"
#include "modules/fluid_lbm/InitialFlow.hpp"

namespace oobleck {

OOBLECK_REGISTER_MODULE("fluid_lbm", FluidLBM);

const Schema& FluidLBM::schema() {
  static const Schema s = [] {
    auto initial = std::make_shared<Schema>("The flow at t = 0 (populations at equilibrium).");
    initial
        ->choice("flow", {"rest", "uniform", "shear", "taylor_green"},
                 "rest; uniform velocity; the imposed shear profile; a Taylor-Green vortex in the x-y plane")
        .fallback("rest");
    initial->vector3("velocity", dim::velocity, "velocity of the uniform flow").fallback("[0, 0, 0]");
    initial->real("amplitude", dim::velocity, "Taylor-Green amplitude A (peak u_x)").fallback("0");
    Schema s(
        "Lattice Boltzmann fluid: D3Q19/D3Q27, TRT or BGK collision, Guo forcing, fused pull stream-collide; "
        "boundaries from the domain (periodic, Lees-Edwards, moving walls). Viscosity from units.tau.");
    s.choice("stencil", {"D3Q19", "D3Q27"}, "discrete velocity set").fallback("D3Q19");
    s.choice("collision", {"trt", "bgk"}, "two-relaxation-time or single-relaxation-time (BGK) collision")
        .fallback("trt");
    s.choice("precision", {"double", "float"},
             "storage of the populations: double, or float holding f_q - w_q (half the memory traffic; "
             "relaxed in double either way)")
        .fallback("double");
    s.real("magic", dim::none,
           "TRT magic parameter Lambda = (tau - 1/2)(1/omega- - 1/2); 3/16 puts bounce-back walls exactly half-way")
        .fallback("0.1875")
        .above(0);
    s.vector3("body_force", dim::force_density, "uniform body force per volume (e.g. a pressure gradient)")
        .fallback("[0, 0, 0]");
    s.block("initial", initial, "initial flow").fallback("{}");
    return s;
  }();
  return s;
}

namespace {
constexpr Phase kPhases[] = {Phase::fluid_collide, Phase::fluid_stream};
}

std::span<const Phase> FluidLBM::phases() const { return kPhases; }

void FluidLBM::configure(const ConfigNode& own, Simulation& sim) {
  const Domain& domain = sim.domain();
  const double tau = sim.units().tau();
  const bool trt = own.text("collision") == "trt";
  relaxation_ = trt ? fluid::Relaxation::trt(tau, own.real("magic")) : fluid::Relaxation::bgk(tau);

  const ConfigNode init = own.block("initial");
  const InitialFlowSpec spec{init.text("flow"), init.vector3("velocity"), init.real("amplitude")};
  if (spec.flow == "taylor_green") {
    if (domain.face(0).name() != "periodic" || domain.face(1).name() != "periodic")
      init.fail("flow", "= 'taylor_green' needs periodic x and y faces (domain.boundary).");
    if (spec.amplitude == 0.0) init.fail("amplitude", "must be non-zero for a Taylor-Green vortex.");
  }
  if (spec.flow == "shear" && !domain.sheared())
    init.fail("flow", "= 'shear' needs an imposed shear (domain.shear_rate).");

  fluid::FluidModel model{tau, own.vector3("body_force")};
  const auto stencil = own.text("stencil") == "D3Q27" ? fluid::StencilTable::of<fluid::D3Q27>()
                                                      : fluid::StencilTable::of<fluid::D3Q19>();
  const fluid::Precision precision = fluid::precision_named(own.text("precision"));
  {  // the populations (two copies) and the fields, against the machine's memory
    const auto c = domain.cells();
    const double cells = (c[0] + 2.0) * (c[1] + 2.0) * (c[2] + 2.0);
    std::ostringstream what;
    what << "the lattice of " << c[0] << " x " << c[1] << " x " << c[2] << " cells (" << stencil.name << ")";
    refuse_beyond_memory(cells * (2.0 * stencil.q * fluid::population_bytes(precision) + 8.0 * sizeof(double)), what.str(),
                         "choose fewer domain.cells or a coarser units.dx.");
  }
  fluid::Lattice& lattice = sim.create_lattice(stencil, model, precision);
  fluid::initialize_equilibrium(lattice, make_initial_flow(spec, domain));
  halo_fill_.emplace(lattice.stencil(), domain);
  (*halo_fill_)(lattice, domain, sim.clock().time());

  // Largest speed to expect: the initial flow, or what the body force drives
  // (Poiseuille between the closest walls, else free acceleration over the run).
  double speed = initial_speed(spec, domain);
  const double force = model.body_force.norm();
  if (force > 0.0) {
    double gap = 0.0;
    for (int a = 0; a < 3; ++a)
      if (!domain.face(a).periodic())
        gap = gap == 0.0 ? domain.cells()[static_cast<std::size_t>(a)]
                         : std::min(gap, double(domain.cells()[static_cast<std::size_t>(a)]));
    speed += gap > 0.0 ? force * gap * gap / (8.0 * sim.units().viscosity_lattice())
                       : force * static_cast<double>(sim.clock().total_steps);
  }
  if (speed > 0.0)
    sim.units().report("Mach_fluid", speed / std::sqrt(fluid::kCs2), sim.units().mach_limit(),
                       "largest expected fluid speed (initial flow, body-force drive) over the speed of sound");

  std::ostringstream c;
  c << "fused pull-stream + " << (trt ? "TRT" : "BGK") << " collision, " << stencil.name << ", "
    << (precision == fluid::Precision::f32 ? "float populations (f - w)" : "double populations");
  if (trt) c << ", Lambda = " << own.real("magic");
  if (force > 0.0) c << ", Guo forcing F = (" << model.body_force.transpose() << ")";
  collide_text_ = c.str();
  std::ostringstream b;
  b << "swap buffers, fill halos: x " << domain.face(0).name() << ", y " << domain.face(1).name() << ", z "
    << domain.face(2).name();
  stream_text_ = b.str();
}

void FluidLBM::run(Phase phase, Simulation& sim) {
  fluid::Lattice& lattice = sim.lattice();
  const bool wrap_x = halo_fill_->sweep_wraps_x();
  if (phase == Phase::fluid_collide) {
    fluid::stream_collide(lattice, relaxation_, wrap_x);
  } else {
    lattice.swap();
    (*halo_fill_)(lattice, sim.domain(), sim.clock().end_of_step_time(), wrap_x);
  }
}

std::string FluidLBM::describe(Phase phase) const {
  return phase == Phase::fluid_collide ? collide_text_ : stream_text_;
}

}  // namespace oobleck
