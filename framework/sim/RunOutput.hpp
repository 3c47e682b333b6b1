#pragma once
// Everything a finished run leaves in its output directory (DESIGN.md sec. 5):
//   <name>.h5     /config (resolved scenario), /units, /timeseries/*, /fields/*, /bodies/*
//                 /snapshots/<step>/ (bodies and spheres at the output.snapshot_every steps)
//   <name>.xdmf   sidecar so ParaView opens the fields
//   <name>_bodies.xdmf  the snapshots as a time series of sphere points (radius, body id)
//   summary.json  final values, units, timings
// Each file is written under a temporary name and renamed when complete.
#include <filesystem>

namespace oobleck {

class Run;

struct RunFiles {
  std::filesystem::path hdf5, xdmf, summary, bodies_xdmf, fluid_xdmf;  // the last two: empty without snapshots
};

/// Creates `directory` and checks that files can be written there, so that a
/// bad output path is refused (InputError) before the run, not after it.
void prepare_output_directory(const std::filesystem::path& directory);
/// Takes the output directory for this process: an exclusive lock on its
/// file `.oobleck.lock`, held until the process ends (however it ends, so a
/// killed run leaves no stale lock). A second run into the same directory is
/// refused (InputError) naming the directory and the lock file. The
/// temporaries a killed run left there are removed.
void lock_output_directory(const std::filesystem::path& directory);

/// Writes the run's output into `directory` (created if missing).
RunFiles write_run_output(const Run& run, const std::filesystem::path& directory);

}  // namespace oobleck
