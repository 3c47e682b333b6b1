#pragma once
// A thin RAII wrapper over the HDF5 C API for what oobleck writes: groups,
// contiguous numeric datasets of any rank, a string dataset, and scalar
// attributes. Every HDF5 failure becomes a RunError naming the file and path.
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace oobleck::io {

class Hdf5File {
 public:
  /// Creates (truncates) the file.
  explicit Hdf5File(const std::filesystem::path& path);
  ~Hdf5File();
  Hdf5File(const Hdf5File&) = delete;
  Hdf5File& operator=(const Hdf5File&) = delete;

  /// Creates a group and any missing parents ("/a/b").
  void group(const std::string& path);
  void write(const std::string& path, std::span<const double> data, const std::vector<std::size_t>& dims);
  void write(const std::string& path, std::span<const float> data, const std::vector<std::size_t>& dims);
  void write(const std::string& path, std::span<const std::int64_t> data, const std::vector<std::size_t>& dims);
  void write_text(const std::string& path, const std::string& text);
  /// Attributes on an existing group or dataset; one of the same name is replaced.
  void attribute(const std::string& path, const std::string& name, double value);
  void attribute(const std::string& path, const std::string& name, const std::string& value);

  /// Flushes and closes; errors surface here rather than in the destructor.
  void close();

 private:
  void drop_attribute(const std::string& path, const std::string& name);
  void write_raw(const std::string& path, hid_t type, const void* data, const std::vector<std::size_t>& dims);
  [[noreturn]] void fail(const std::string& what) const;

  std::string name_;
  hid_t file_ = -1;
};

}  // namespace oobleck::io
