#pragma once
// XDMF 3 sidecar describing the fluid fields of an oobleck HDF5 file, so
// ParaView (Xdmf3 reader) opens them. The fields are stored (nx, ny, nz, ...)
// with z fastest; a structured mesh with explicit point coordinates maps each
// value to its true position, so x in ParaView is x in oobleck.
#include <array>
#include <string>
#include <vector>

namespace oobleck::io {

struct XdmfField {
  std::string name;
  std::string dataset;  // path inside the HDF5 file
  int components;       // 1 (scalar), 3 (vector) or 6 (symmetric tensor xx xy xz yy yz zz)
};

/// One snapshot group (/snapshots/<step>) and its time.
struct XdmfFrame {
  std::string group;
  double time;
};
/// A temporal collection of the snapshots' spheres as points, with their
/// radius and owning body id (ParaView: Glyph with Sphere, scale by radius).
std::string xdmf_snapshots(const std::string& hdf5_name, const std::vector<XdmfFrame>& frames, std::size_t spheres);
/// A temporal collection of the snapshots' fluid subsamples (<group>/fluid/velocity)
/// on the sample points stored at `coordinates_dataset`.
std::string xdmf_fluid_snapshots(const std::string& hdf5_name, const std::vector<XdmfFrame>& frames,
                                 const std::array<int, 3>& points, const std::string& coordinates_dataset);

std::string xdmf_fields(const std::string& hdf5_name, const std::array<int, 3>& cells,
                        const std::string& coordinates_dataset, const std::vector<XdmfField>& fields, double time);

}  // namespace oobleck::io
