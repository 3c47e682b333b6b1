#include "framework/sim/RunOutput.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <list>

#include "framework/core/AtomicFile.hpp"
#include "framework/core/BlockAverage.hpp"
#include "framework/core/Error.hpp"
#include "framework/fluid/Fields.hpp"
#include "framework/io/Hdf5File.hpp"
#include "framework/io/Json.hpp"
#include "framework/io/Xdmf.hpp"
#include "framework/sim/Run.hpp"

namespace oobleck {
namespace {

using io::Hdf5File, io::Json, io::XdmfField, io::XdmfFrame;

void write_units(Hdf5File& h5, const Simulation& sim) {
  const Units& u = sim.units();
  h5.group("/units");
  h5.attribute("/units", "physical", u.physical() ? 1.0 : 0.0);
  h5.attribute("/units", "dx", u.dx());
  h5.attribute("/units", "dt", u.dt());
  h5.attribute("/units", "tau", u.tau());
  h5.attribute("/units", "viscosity_lattice", u.viscosity_lattice());
  for (const auto& g : u.groups()) h5.attribute("/units", g.name, g.value);
}

void write_timeseries(Hdf5File& h5, const Simulation& sim) {
  const Timeseries& ts = sim.timeseries();
  const Units& u = sim.units();
  const std::size_t rows = ts.steps().size();
  h5.group("/timeseries");
  h5.attribute("/timeseries", "steady_start_step", static_cast<double>(ts.steady_start()));
  std::vector<std::int64_t> steps(ts.steps().begin(), ts.steps().end());
  h5.write("/timeseries/step", steps, {rows});
  std::vector<double> values(rows);
  for (std::size_t i = 0; i < rows; ++i) values[i] = u.to_si(static_cast<double>(ts.steps()[i]), dim::time);
  h5.write("/timeseries/time", values, {rows});
  h5.attribute("/timeseries/time", "unit", u.label(dim::time));
  for (const auto& c : ts.columns()) {
    for (std::size_t i = 0; i < rows; ++i) values[i] = u.to_si(c.values[i], c.dimension);
    const std::string path = "/timeseries/" + c.name;
    h5.write(path, values, {rows});
    h5.attribute(path, "unit", u.label(c.dimension));
    h5.attribute(path, "description", c.doc);
    if (!c.symbol.empty()) h5.attribute(path, "symbol", c.symbol);
    if (!c.panel.empty()) h5.attribute(path, "panel", c.panel);
  }
}

/// Final fluid fields, stored (nx, ny, nz[, components]) with z fastest, in SI when the scenario is.
void write_fields(Hdf5File& h5, const Simulation& sim) {
  const fluid::Lattice& lat = sim.lattice();
  const Units& u = sim.units();
  fluid::FluidFieldArrays cell;
  fluid::fluid_fields(lat, cell);
  const int nx = lat.cells()[0], ny = lat.cells()[1], nz = lat.cells()[2];
  const std::size_t n = lat.interior_cells();
  std::vector<double> rho(n), vel(3 * n), stress(6 * n);
  std::vector<float> xyz(3 * n);
  for (int x = 0; x < nx; ++x)
    for (int y = 0; y < ny; ++y)
      for (int z = 0; z < nz; ++z) {
        const auto X = static_cast<std::size_t>(x), Y = static_cast<std::size_t>(y), Z = static_cast<std::size_t>(z);
        const std::size_t out = (X * static_cast<std::size_t>(ny) + Y) * static_cast<std::size_t>(nz) + Z;
        const std::size_t in = X + static_cast<std::size_t>(nx) * (Y + static_cast<std::size_t>(ny) * Z);
        rho[out] = u.to_si(cell.density[in], dim::density);
        const std::array<int, 3> c{x, y, z};
        for (std::size_t d = 0; d < 3; ++d) {
          vel[3 * out + d] = u.to_si(cell.velocity[3 * in + d], dim::velocity);
          xyz[3 * out + d] = static_cast<float>(u.to_si(c[d] + 0.5, dim::length));
        }
        for (std::size_t k = 0; k < 6; ++k) stress[6 * out + k] = u.to_si(cell.viscous_stress[6 * in + k], dim::stress);
      }
  const std::vector<std::size_t> dims{static_cast<std::size_t>(nx), static_cast<std::size_t>(ny),
                                      static_cast<std::size_t>(nz)};
  auto with = [&](std::size_t components) { return std::vector<std::size_t>{dims[0], dims[1], dims[2], components}; };
  h5.group("/fields");
  h5.attribute("/fields", "step", static_cast<double>(sim.clock().step));
  h5.write("/fields/density", rho, dims);
  h5.attribute("/fields/density", "unit", u.label(dim::density));
  h5.write("/fields/velocity", vel, with(3));
  h5.attribute("/fields/velocity", "unit", u.label(dim::velocity));
  h5.write("/fields/viscous_stress", stress, with(6));
  h5.attribute("/fields/viscous_stress", "unit", u.label(dim::stress));
  h5.attribute("/fields/viscous_stress", "components", "xx xy xz yy yz zz");
  h5.write("/fields/coordinates", xyz, with(3));
  h5.attribute("/fields/coordinates", "unit", u.label(dim::length));
}

/// Final state of the bodies and their spheres, (n, 3) arrays, orientation (n, 4) as w, x, y, z.
void write_bodies(Hdf5File& h5, const Simulation& sim) {
  const bodies::Bodies& b = sim.bodies();
  const Units& u = sim.units();
  const std::size_t n = b.size(), m = b.sphere_count();
  auto vectors = [&](const std::string& path, const std::vector<Eigen::Vector3d>& v, Dimension d) {
    std::vector<double> flat(3 * v.size());
    for (std::size_t i = 0; i < v.size(); ++i)
      for (std::size_t k = 0; k < 3; ++k) flat[3 * i + k] = u.to_si(v[i][static_cast<int>(k)], d);
    h5.write(path, flat, {v.size(), 3});
    h5.attribute(path, "unit", u.label(d));
  };
  auto scalars = [&](const std::string& path, const std::vector<double>& v, Dimension d) {
    std::vector<double> flat(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) flat[i] = u.to_si(v[i], d);
    h5.write(path, flat, {v.size()});
    h5.attribute(path, "unit", u.label(d));
  };
  h5.group("/bodies");
  h5.attribute("/bodies", "step", static_cast<double>(sim.clock().step));
  h5.write("/bodies/id", std::span<const std::int64_t>(b.id), {n});
  vectors("/bodies/position", b.position, dim::length);
  vectors("/bodies/velocity", b.velocity, dim::velocity);
  vectors("/bodies/angular_velocity", b.angular_velocity, dim::rate);
  std::vector<double> q(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& o = b.orientation[i];
    q[4 * i] = o.w(), q[4 * i + 1] = o.x(), q[4 * i + 2] = o.y(), q[4 * i + 3] = o.z();
  }
  h5.write("/bodies/orientation", q, {n, 4});
  h5.attribute("/bodies/orientation", "components", "w x y z (body frame to space)");
  scalars("/bodies/mass", b.mass, dim::mass);
  std::vector<double> radii(n);
  for (std::size_t i = 0; i < n; ++i) radii[i] = b.equivalent_radius(static_cast<int>(i));
  scalars("/bodies/equivalent_radius", radii, dim::length);
  std::vector<std::int64_t> owner(b.body.begin(), b.body.end());
  h5.write("/bodies/spheres/body", owner, {m});
  scalars("/bodies/spheres/radius", b.radius, dim::length);
  vectors("/bodies/spheres/offset", b.offset, dim::length);
  vectors("/bodies/spheres/position", b.sphere_position, dim::length);
}

/// /snapshots/<step>/: bodies (n, 3) position, velocity, angular_velocity, (n, 4) orientation; spheres
/// (m, 3) position and offset, (m) radius and body. Returns the groups' steps and times for the XDMF.
std::vector<XdmfFrame> write_snapshots(Hdf5File& h5, const Simulation& sim) {
  const bodies::Snapshots& snaps = sim.snapshots();
  const bodies::Bodies& b = sim.bodies();
  const Units& u = sim.units();
  const std::size_t n = snaps.bodies(), m = snaps.spheres();
  std::vector<XdmfFrame> frames;
  std::vector<double> flat;
  h5.group("/snapshots");
  for (std::size_t f = 0; f < snaps.frames(); ++f) {
    const std::string g = "/snapshots/" + std::to_string(snaps.step(f));
    h5.group(g + "/spheres");
    h5.attribute(g, "time", u.to_si(static_cast<double>(snaps.step(f)), dim::time));
    auto body_part = [&](const std::string& name, int first, int count, Dimension d) {
      flat.resize(n * static_cast<std::size_t>(count));
      for (std::size_t i = 0; i < n; ++i)
        for (int k = 0; k < count; ++k)
          flat[i * static_cast<std::size_t>(count) + static_cast<std::size_t>(k)] =
              u.to_si(snaps.body(f, i)[first + k], d);
      h5.write(g + "/" + name, flat, {n, static_cast<std::size_t>(count)});
      h5.attribute(g + "/" + name, "unit", u.label(d));
    };
    body_part("position", 0, 3, dim::length);
    body_part("orientation", 3, 4, dim::none);
    body_part("velocity", 7, 3, dim::velocity);
    body_part("angular_velocity", 10, 3, dim::rate);
    std::vector<float> points(3 * m);
    for (std::size_t s = 0; s < m; ++s)
      for (std::size_t k = 0; k < 3; ++k)
        points[3 * s + k] = static_cast<float>(u.to_si(snaps.sphere(f, s)[k], dim::length));
    h5.write(g + "/spheres/position", points, {m, 3});
    std::vector<double> radius(m), offset(3 * m);
    std::vector<std::int64_t> owner(m);
    for (std::size_t s = 0; s < m; ++s) {
      radius[s] = u.to_si(snaps.sphere(f, s)[3], dim::length);
      owner[s] = b.id[static_cast<std::size_t>(b.body[s])];
      for (std::size_t k = 0; k < 3; ++k) offset[3 * s + k] = u.to_si(b.offset[s][static_cast<int>(k)], dim::length);
    }
    h5.write(g + "/spheres/radius", radius, {m});
    h5.write(g + "/spheres/offset", offset, {m, 3});
    h5.write(g + "/spheres/body", owner, {m});
    frames.push_back({g, u.to_si(static_cast<double>(snaps.step(f)), dim::time)});
  }
  return frames;
}

/// /snapshots/<step>/fluid/velocity, (px, py, pz, 3) with z fastest like /fields, on the sample points
/// /snapshots/fluid_coordinates. Returns the frames for the XDMF.
std::vector<XdmfFrame> write_fluid_samples(Hdf5File& h5, const Simulation& sim) {
  const fluid::VelocitySamples& samples = sim.fluid_samples();
  const Units& u = sim.units();
  const int px = samples.points()[0], py = samples.points()[1], pz = samples.points()[2];
  const std::size_t points = static_cast<std::size_t>(px) * static_cast<std::size_t>(py) * static_cast<std::size_t>(pz);
  const std::vector<std::size_t> dims{static_cast<std::size_t>(px), static_cast<std::size_t>(py),
                                      static_cast<std::size_t>(pz), 3};
  auto out_index = [&](int i, int j, int k) {
    return 3 * ((static_cast<std::size_t>(i) * static_cast<std::size_t>(py) + static_cast<std::size_t>(j)) *
                    static_cast<std::size_t>(pz) +
                static_cast<std::size_t>(k));
  };
  h5.group("/snapshots");
  std::vector<float> xyz(3 * points);
  for (int i = 0; i < px; ++i)
    for (int j = 0; j < py; ++j)
      for (int k = 0; k < pz; ++k) {
        const int c[3] = {samples.cell(i), samples.cell(j), samples.cell(k)};
        for (std::size_t d = 0; d < 3; ++d)
          xyz[out_index(i, j, k) + d] = static_cast<float>(u.to_si(c[d] + 0.5, dim::length));
      }
  h5.write("/snapshots/fluid_coordinates", xyz, dims);
  h5.attribute("/snapshots/fluid_coordinates", "unit", u.label(dim::length));
  std::vector<XdmfFrame> frames;
  std::vector<double> velocity(3 * points);
  for (std::size_t f = 0; f < samples.frames(); ++f) {
    const std::string g = "/snapshots/" + std::to_string(samples.step(f));
    h5.group(g + "/fluid");
    h5.attribute(g, "time", u.to_si(static_cast<double>(samples.step(f)), dim::time));
    for (int i = 0; i < px; ++i)
      for (int j = 0; j < py; ++j)
        for (int k = 0; k < pz; ++k)
          for (std::size_t d = 0; d < 3; ++d)
            velocity[out_index(i, j, k) + d] = u.to_si(samples.velocity(f, i, j, k)[d], dim::velocity);
    h5.write(g + "/fluid/velocity", velocity, dims);
    h5.attribute(g + "/fluid/velocity", "unit", u.label(dim::velocity));
    h5.attribute(g + "/fluid", "stride", static_cast<double>(samples.stride()));
    frames.push_back({g, u.to_si(static_cast<double>(samples.step(f)), dim::time)});
  }
  return frames;
}

Json summary(const Run& run) {
  const Simulation& sim = run.simulation();
  const Units& u = sim.units();
  const Timeseries& ts = sim.timeseries();
  Json j = Json::object();
  j["scenario"] = run.name();
  if (!run.variant().empty()) j["variant"] = run.variant();
  j["steps"] = sim.clock().step;
  j["complete"] = sim.clock().step >= sim.clock().total_steps;  // false after a signal stopped it
  j["time"] = u.to_si(sim.clock().time(), dim::time);
  j["time_unit"] = u.label(dim::time);
  if (sim.domain().sheared()) j["strain"] = sim.domain().strain(sim.clock().time());
  j["wall_time_s"] = run.wall_seconds();
  if (sim.has_lattice() && run.wall_seconds() > 0)
    j["mlups"] = static_cast<double>(sim.lattice().interior_cells()) * static_cast<double>(sim.clock().step) /
                 run.wall_seconds() / 1e6;

  Json& units = j["units"];
  units["physical"] = u.physical();
  units["dx"] = u.dx();
  units["dt"] = u.dt();
  units["tau"] = u.tau();
  units["viscosity_lattice"] = u.viscosity_lattice();
  if (const auto& stress = sim.domain().imposed_stress()) {  // the rate is an observable
    units["shear_stress_lattice"] = *stress;
    units["shear_stress"] = u.to_si(*stress, dim::stress);
  } else if (sim.domain().sheared()) {
    units["shear_rate_lattice"] = std::abs(sim.domain().shear_rate());
    units["shear_rate"] = u.to_si(std::abs(sim.domain().shear_rate()), dim::rate);  // the physical one
  }
  units["stokes_scale"] = u.stokes_scale();
  if (u.stokes_rescaled()) {
    Json::Array keys;
    for (const auto& k : u.rescaled_keys()) keys.emplace_back(k);
    units["stokes_rescaled_keys"] = std::move(keys);
  }
  Json::Array warnings;
  for (const auto& g : u.groups()) {
    j["dimensionless"][g.name] = g.value;
    if (g.exceeded())
      warnings.emplace_back(g.name + " = " + std::to_string(g.value) + " exceeds its limit " +
                            std::to_string(*g.limit));
  }

  // Steady-state averages over the rows from ts.steady_start() on (block averaging).
  Json& obs = j["observables"] = Json::object();
  std::vector<std::pair<std::string, BlockAverage>> averages;
  const std::size_t first = ts.steady_row();
  if (!ts.empty()) {
    j["steady_state"]["from_step"] = ts.steady_start();
    j["steady_state"]["samples"] = static_cast<double>(ts.steps().size() - std::min(first, ts.steps().size()));
    const Timeseries::Column* strain = ts.find("strain");  // recorded where the rate varies
    if (strain && first < strain->values.size())
      j["steady_state"]["from_strain"] = strain->values[first];
    else if (sim.domain().sheared() && !strain)
      j["steady_state"]["from_strain"] = std::abs(sim.domain().shear_rate()) * static_cast<double>(ts.steady_start());
    if (first >= ts.steps().size())
      warnings.emplace_back(
          "no steady-state averages: the run ends before its discarded start-up (observers."
          "discard_strain or discard_fraction)");
  }
  for (const auto& c : ts.columns()) {
    Json& o = obs[c.name];
    o["initial"] = c.values.empty() ? NAN : u.to_si(c.values.front(), c.dimension);
    o["final"] = c.values.empty() ? NAN : u.to_si(c.values.back(), c.dimension);
    BlockAverage steady = block_average(std::span<const double>(c.values).subspan(std::min(first, c.values.size())));
    steady.mean = u.to_si(steady.mean, c.dimension);  // to_si is a pure scale: the error converts alike
    steady.error = u.to_si(steady.error, c.dimension);
    o["mean"] = steady.mean;
    o["err"] = steady.error;
    o["unit"] = u.label(c.dimension);
    if (!c.symbol.empty()) o["symbol"] = c.symbol;
    averages.emplace_back(c.name, steady);
  }
  // The paper's quantities under the short names their columns declare, for
  // the tools (tools/sweep, tools/rheology, tools/compare).
  for (std::size_t k = 0; k < ts.columns().size(); ++k)
    if (const std::string& symbol = ts.columns()[k].symbol; !symbol.empty()) {
      j["rheology"][symbol]["mean"] = averages[k].second.mean;
      j["rheology"][symbol]["err"] = averages[k].second.error;
    }
  auto average = [&](const std::string& column) -> const BlockAverage* {
    for (const auto& [name, a] : averages)
      if (name == column) return &a;
    return nullptr;
  };
  const BlockAverage* sigma = average("stress_xy");
  for (const auto& g : u.groups())
    if (g.name == "sigma_0" && sigma) {  // reported in SI: sigma_tilde = sigma_shear / sigma_0
      j["dimensionless"]["sigma_tilde"] = sigma->mean / g.value;
      j["rheology"]["sigma_tilde"]["mean"] = sigma->mean / g.value;
      j["rheology"]["sigma_tilde"]["err"] = sigma->error / g.value;
    }
  for (const auto& r : sim.results()) {
    // "a.b.c" becomes {"a": {"b": {"c": value}}}.
    Json* node = &j;
    std::string rest = r.name;
    for (auto dot = rest.find('.'); dot != std::string::npos; dot = rest.find('.')) {
      node = &(*node)[rest.substr(0, dot)];
      rest = rest.substr(dot + 1);
    }
    if (r.array) {
      Json::Array values;
      for (double v : r.values) values.emplace_back(u.to_si(v, r.dimension));
      (*node)[rest] = Json(std::move(values));
    } else {
      (*node)[rest] = u.to_si(r.value, r.dimension);
    }
  }
  Json& timing = j["timing_s"] = Json::object();
  for (const auto& t : run.scheduler().timings()) timing[std::string(phase_name(t.phase)) + "." + t.module] = t.seconds;
  j["warnings"] = Json(std::move(warnings));
  Json::Array plugins;
  for (const auto& p : run.plugin_log()) plugins.emplace_back(p);
  j["plugins"] = Json(std::move(plugins));
  return j;
}

}  // namespace

void prepare_output_directory(const std::filesystem::path& directory) {
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec)
    throw InputError("output directory '" + directory.string() + "' cannot be created: " + ec.message() +
                     ". Choose another with --out DIR or output.directory.");
  const auto probe = directory / ".oobleck-write-test";
  if (!std::ofstream(probe))
    throw InputError("output directory '" + directory.string() +
                     "' is not writable. Choose another with --out DIR or output.directory.");
  std::filesystem::remove(probe, ec);
}

void lock_output_directory(const std::filesystem::path& directory) {
  const auto lock = directory / ".oobleck.lock";
  const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0)
    throw InputError("output directory '" + directory.string() + "': cannot open its lock file '" + lock.string() +
                     "': " + std::strerror(errno) + ".");
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    throw InputError("output directory '" + directory.string() + "' is in use by another oobleck run (it holds '" +
                     lock.string() + "'); give this run another --out, or wait for that one to end.");
  }
  // The descriptor stays open, and the lock held, until the process ends.
  // Holding it, no other run writes here: temporaries left (`<file>.tmp<pid>`,
  // AtomicFile) are those of a run that was killed, and go.
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(directory, ec))
    if (AtomicFile::is_temporary(entry.path())) std::filesystem::remove(entry.path(), ec);
}

RunFiles write_run_output(const Run& run, const std::filesystem::path& directory) {
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec) throw RunError("cannot create output directory '" + directory.string() + "': " + ec.message());
  const Simulation& sim = run.simulation();
  RunFiles files{
      directory / (run.name() + ".h5"), directory / (run.name() + ".xdmf"), directory / "summary.json", {}, {}};
  const bool fields = run.write_fields() && sim.has_lattice();
  // Every file is written under its temporary name first and renamed only once
  // all are complete, summary.json last: a failed write (a full disk) leaves
  // the previous output as it was.
  std::list<AtomicFile> staged;
  const auto stage_text = [&staged](const std::filesystem::path& path, const std::string& text) {
    staged.emplace_back(path).write({text});
  };
  std::vector<XdmfFrame> frames, fluid_frames;
  {
    AtomicFile& file = staged.emplace_back(files.hdf5);
    Hdf5File h5(files.hdf5.string());  // built in memory, then written through `file`
    h5.write_text("/config", run.resolved_config());
    write_units(h5, sim);
    if (!sim.timeseries().empty()) write_timeseries(h5, sim);
    if (fields) write_fields(h5, sim);
    if (!sim.bodies().empty()) write_bodies(h5, sim);
    if (sim.snapshots().frames() > 0) frames = write_snapshots(h5, sim);
    if (sim.fluid_samples().frames() > 0) fluid_frames = write_fluid_samples(h5, sim);
    h5.save(file);
  }
  if (fields) {
    const std::vector<XdmfField> fields{{"velocity", "/fields/velocity", 3},
                                        {"density", "/fields/density", 1},
                                        {"viscous_stress", "/fields/viscous_stress", 6}};
    stage_text(files.xdmf, io::xdmf_fields(files.hdf5.filename().string(), sim.lattice().cells(), "/fields/coordinates",
                                           fields, sim.units().to_si(sim.clock().time(), dim::time)));
  } else {
    files.xdmf.clear();
  }
  if (!frames.empty()) {
    files.bodies_xdmf = directory / (run.name() + "_bodies.xdmf");
    stage_text(files.bodies_xdmf,
               io::xdmf_snapshots(files.hdf5.filename().string(), frames, sim.snapshots().spheres()));
  }
  if (!fluid_frames.empty()) {
    files.fluid_xdmf = directory / (run.name() + "_fluid.xdmf");
    stage_text(files.fluid_xdmf,
               io::xdmf_fluid_snapshots(files.hdf5.filename().string(), fluid_frames, sim.fluid_samples().points(),
                                        "/snapshots/fluid_coordinates"));
  }
  stage_text(files.summary, summary(run).dump());
  for (AtomicFile& file : staged) file.commit();
  return files;
}

}  // namespace oobleck
