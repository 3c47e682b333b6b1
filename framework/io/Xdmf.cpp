#include "framework/io/Xdmf.hpp"

#include <sstream>

namespace oobleck::io {

std::string xdmf_fields(const std::string& hdf5_name, const std::array<int, 3>& cells,
                        const std::string& coordinates_dataset, const std::vector<XdmfField>& fields, double time) {
  std::ostringstream s;
  const std::string dims = std::to_string(cells[0]) + " " + std::to_string(cells[1]) + " " + std::to_string(cells[2]);
  s << "<?xml version=\"1.0\" ?>\n"
    << "<Xdmf Version=\"3.0\">\n"
    << "  <Domain>\n"
    << "    <Grid Name=\"fluid\" GridType=\"Uniform\">\n"
    << "      <Time Value=\"" << time << "\"/>\n"
    << "      <Topology TopologyType=\"3DSMesh\" Dimensions=\"" << dims << "\"/>\n"
    << "      <Geometry GeometryType=\"XYZ\">\n"
    << "        <DataItem Dimensions=\"" << dims << " 3\" NumberType=\"Float\" Precision=\"4\" Format=\"HDF\">"
    << hdf5_name << ":" << coordinates_dataset << "</DataItem>\n"
    << "      </Geometry>\n";
  for (const auto& f : fields) {
    const char* type = f.components == 6 ? "Tensor6" : f.components == 3 ? "Vector" : "Scalar";
    s << "      <Attribute Name=\"" << f.name << "\" AttributeType=\"" << type << "\" Center=\"Node\">\n"
      << "        <DataItem Dimensions=\"" << dims;
    if (f.components > 1) s << " " << f.components;
    s << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << hdf5_name << ":" << f.dataset << "</DataItem>\n"
      << "      </Attribute>\n";
  }
  s << "    </Grid>\n  </Domain>\n</Xdmf>\n";
  return s.str();
}

std::string xdmf_snapshots(const std::string& hdf5_name, const std::vector<XdmfFrame>& frames, std::size_t spheres) {
  std::ostringstream s;
  const std::string m = std::to_string(spheres);
  s << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n"
    << "    <Grid Name=\"bodies\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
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
  s << "    </Grid>\n  </Domain>\n</Xdmf>\n";
  return s.str();
}

}  // namespace oobleck::io
