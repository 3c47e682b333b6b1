#pragma once
// Solid volume fraction of lattice cells covered by one body (a union of
// spheres). Each cell [x, x+1) x [y, y+1) x [z, z+1) is sampled by n x n
// lines along x through the midpoints of its (y, z) sub-squares; on each
// line the chords of the spheres are merged, so overlaps within the body
// count once, and their lengths inside the cell are exact. A cell is the
// mean over its lines: 1 inside, 0 outside, and the sampled fraction where
// the surface cuts it.
//
// The work is done per line of the body's bounding box rather than per
// cell: one square root per sphere and line, whose chord is then shared out
// over the row of cells it lies in, branch-free (the cells it misses get 0).
#include <Eigen/Core>
#include <span>

namespace oobleck {

/// Fractions of the cells of the box with lower corner `lo` and `size`
/// cells per axis (x fastest: out[x + size.x (y + size.y z)]), inside the
/// union of spheres (centres, radii), with `lines` lines per axis.
void solid_fractions(const Eigen::Vector3i& lo, const Eigen::Vector3i& size, std::span<const Eigen::Vector3d> centres,
                     std::span<const double> radii, int lines, std::span<double> out);

}  // namespace oobleck
