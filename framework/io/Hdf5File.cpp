#include "framework/io/Hdf5File.hpp"

#include "framework/core/Error.hpp"

namespace oobleck::io {
namespace {

/// Closes an HDF5 handle with the matching function on scope exit.
struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Handle() {
    if (id >= 0) close(id);
  }
};

/// Link-creation properties that create missing parent groups ("/a/b/c").
Handle parents_created() {
  const hid_t plist = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(plist, 1);
  return Handle{plist, H5Pclose};  // a prvalue: never copied, closed once
}

}  // namespace

Hdf5File::Hdf5File(std::string name) : name_(std::move(name)) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported as exceptions instead
  const Handle access{H5Pcreate(H5P_FILE_ACCESS), H5Pclose};
  constexpr std::size_t kGrowth = std::size_t{1} << 22;  // the memory image grows by 4 MiB
  if (access.id < 0 || H5Pset_fapl_core(access.id, kGrowth, false) < 0) fail("cannot set up the in-memory file");
  file_ = H5Fcreate(name_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.id);
  if (file_ < 0) fail("cannot create the file");
}

Hdf5File::~Hdf5File() {
  if (file_ >= 0) H5Fclose(file_);
}

void Hdf5File::save(AtomicFile& file) {
  if (H5Fflush(file_, H5F_SCOPE_GLOBAL) < 0) fail("cannot flush the file");
  const ssize_t size = H5Fget_file_image(file_, nullptr, 0);
  if (size < 0) fail("cannot take the file's image");
  std::string image(static_cast<std::size_t>(size), '\0');
  if (H5Fget_file_image(file_, image.data(), image.size()) != size) fail("cannot take the file's image");
  file.write({image});
}

void Hdf5File::fail(const std::string& what) const { throw RunError("HDF5 output '" + name_ + "': " + what + "."); }

void Hdf5File::group(const std::string& path) {
  const Handle plist = parents_created();
  if (H5Lexists(file_, path.c_str(), H5P_DEFAULT) > 0) return;
  Handle g{H5Gcreate2(file_, path.c_str(), plist.id, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
  if (g.id < 0) fail("cannot create group " + path);
}

void Hdf5File::write_raw(const std::string& path, hid_t type, const void* data, const std::vector<std::size_t>& dims) {
  std::vector<hsize_t> d(dims.begin(), dims.end());
  Handle space{H5Screate_simple(static_cast<int>(d.size()), d.data(), nullptr), H5Sclose};
  const Handle plist = parents_created();
  Handle set{H5Dcreate2(file_, path.c_str(), type, space.id, plist.id, H5P_DEFAULT, H5P_DEFAULT), H5Dclose};
  if (set.id < 0) fail("cannot create dataset " + path);
  if (H5Dwrite(set.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) fail("cannot write dataset " + path);
}

void Hdf5File::write(const std::string& path, std::span<const double> data, const std::vector<std::size_t>& dims) {
  write_raw(path, H5T_NATIVE_DOUBLE, data.data(), dims);
}
void Hdf5File::write(const std::string& path, std::span<const float> data, const std::vector<std::size_t>& dims) {
  write_raw(path, H5T_NATIVE_FLOAT, data.data(), dims);
}
void Hdf5File::write(const std::string& path, std::span<const std::int64_t> data,
                     const std::vector<std::size_t>& dims) {
  write_raw(path, H5T_NATIVE_INT64, data.data(), dims);
}

void Hdf5File::write_text(const std::string& path, const std::string& text) {
  Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(type.id, text.size() + 1);
  H5Tset_cset(type.id, H5T_CSET_UTF8);
  Handle space{H5Screate(H5S_SCALAR), H5Sclose};
  const Handle plist = parents_created();
  Handle set{H5Dcreate2(file_, path.c_str(), type.id, space.id, plist.id, H5P_DEFAULT, H5P_DEFAULT), H5Dclose};
  if (set.id < 0) fail("cannot create dataset " + path);
  if (H5Dwrite(set.id, type.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, text.c_str()) < 0) fail("cannot write " + path);
}

void Hdf5File::drop_attribute(const std::string& path, const std::string& name) {
  if (H5Aexists_by_name(file_, path.c_str(), name.c_str(), H5P_DEFAULT) > 0 &&
      H5Adelete_by_name(file_, path.c_str(), name.c_str(), H5P_DEFAULT) < 0)
    fail("cannot replace attribute " + path + "@" + name);
}

void Hdf5File::attribute(const std::string& path, const std::string& name, double value) {
  drop_attribute(path, name);
  Handle space{H5Screate(H5S_SCALAR), H5Sclose};
  Handle attr{H5Acreate_by_name(file_, path.c_str(), name.c_str(), H5T_NATIVE_DOUBLE, space.id, H5P_DEFAULT,
                                H5P_DEFAULT, H5P_DEFAULT),
              H5Aclose};
  if (attr.id < 0 || H5Awrite(attr.id, H5T_NATIVE_DOUBLE, &value) < 0)
    fail("cannot write attribute " + path + "@" + name);
}

void Hdf5File::attribute(const std::string& path, const std::string& name, const std::string& value) {
  drop_attribute(path, name);
  Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(type.id, value.size() + 1);
  H5Tset_cset(type.id, H5T_CSET_UTF8);
  Handle space{H5Screate(H5S_SCALAR), H5Sclose};
  Handle attr{
      H5Acreate_by_name(file_, path.c_str(), name.c_str(), type.id, space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
      H5Aclose};
  if (attr.id < 0 || H5Awrite(attr.id, type.id, value.c_str()) < 0) fail("cannot write attribute " + path + "@" + name);
}

}  // namespace oobleck::io
