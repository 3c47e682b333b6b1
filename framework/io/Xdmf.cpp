#include "framework/io/Xdmf.hpp"

#include <sstream>

namespace oobleck::io {
namespace {

/// One structured grid: the points at `coordinates`, each field a node attribute.
void structured_grid(std::ostringstream& s, const std::string& indent, const std::string& name, double time,
                     const std::array<int, 3>& points, const std::string& hdf5_name,
                     const std::string& coordinates_dataset, const std::vector<XdmfField>& fields) {
  const std::string dims =
      std::to_string(points[0]) + " " + std::to_string(points[1]) + " " + std::to_string(points[2]);
  s << indent << "<Grid Name=\"" << name << "\" GridType=\"Uniform\">\n"
    << indent << "  <Time Value=\"" << time << "\"/>\n"
    << indent << "  <Topology TopologyType=\"3DSMesh\" Dimensions=\"" << dims << "\"/>\n"
    << indent << "  <Geometry GeometryType=\"XYZ\">\n"
    << indent << "    <DataItem Dimensions=\"" << dims << " 3\" NumberType=\"Float\" Precision=\"4\" Format=\"HDF\">"
    << hdf5_name << ":" << coordinates_dataset << "</DataItem>\n"
    << indent << "  </Geometry>\n";
  for (const auto& f : fields) {
    const char* type = f.components == 6 ? "Tensor6" : f.components == 3 ? "Vector" : "Scalar";
    s << indent << "  <Attribute Name=\"" << f.name << "\" AttributeType=\"" << type << "\" Center=\"Node\">\n"
      << indent << "    <DataItem Dimensions=\"" << dims;
    if (f.components > 1) s << " " << f.components;
    s << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << hdf5_name << ":" << f.dataset << "</DataItem>\n"
      << indent << "  </Attribute>\n";
  }
  s << indent << "</Grid>\n";
}

const char* kHead = "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n";
const char* kTail = "  </Domain>\n</Xdmf>\n";

}  // namespace

std::string xdmf_fields(const std::string& hdf5_name, const std::array<int, 3>& cells,
                        const std::string& coordinates_dataset, const std::vector<XdmfField>& fields, double time) {
  std::ostringstream s;
  s << kHead;
  structured_grid(s, "    ", "fluid", time, cells, hdf5_name, coordinates_dataset, fields);
  s << kTail;
  return s.str();
}

std::string xdmf_fluid_snapshots(const std::string& hdf5_name, const std::vector<XdmfFrame>& frames,
                                 const std::array<int, 3>& points, const std::string& coordinates_dataset) {
  std::ostringstream s;
  s << kHead << "    <Grid Name=\"fluid\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& f : frames)
    structured_grid(s, "      ", "fluid_samples", f.time, points, hdf5_name, coordinates_dataset,
                    {{"velocity", f.group + "/fluid/velocity", 3}});
  s << "    </Grid>\n" << kTail;
  return s.str();
}

std::string xdmf_snapshots(const std::string& hdf5_name, const std::vector<XdmfFrame>& frames, std::size_t spheres) {
  std::ostringstream s;
  const std::string m = std::to_string(spheres);
  s << kHead << "    <Grid Name=\"bodies\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& f : frames) {
    s << "      <Grid Name=\"spheres\" GridType=\"Uniform\">\n"
      << "        <Time Value=\"" << f.time << "\"/>\n"
      << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << m << "\"/>\n"
      << "        <Geometry GeometryType=\"XYZ\">\n"
      << "          <DataItem Dimensions=\"" << m << " 3\" NumberType=\"Float\" Precision=\"4\" Format=\"HDF\">"
      << hdf5_name << ":" << f.group << "/spheres/position</DataItem>\n"
      << "        </Geometry>\n"
      << "        <Attribute Name=\"radius\" AttributeType=\"Scalar\" Center=\"Node\">\n"
      << "          <DataItem Dimensions=\"" << m << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
      << hdf5_name << ":" << f.group << "/spheres/radius</DataItem>\n"
      << "        </Attribute>\n"
      << "        <Attribute Name=\"body\" AttributeType=\"Scalar\" Center=\"Node\">\n"
      << "          <DataItem Dimensions=\"" << m << "\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">"
      << hdf5_name << ":" << f.group << "/spheres/body</DataItem>\n"
      << "        </Attribute>\n"
      << "      </Grid>\n";
  }
  s << "    </Grid>\n" << kTail;
  return s.str();
}

}  // namespace oobleck::io
