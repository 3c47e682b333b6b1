#pragma once
// A thin RAII wrapper over the HDF5 C API for what oobleck writes: groups,
// contiguous numeric datasets of any rank, a string dataset, and scalar
// attributes. Every HDF5 failure becomes a RunError naming the file and path.
// The file is built in memory (HDF5's core driver) and its bytes are written
// out by save(): HDF5 itself never meets a failing disk, whose half-written
// files its library shutdown cannot close.
#include <hdf5.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "framework/core/AtomicFile.hpp"

namespace oobleck::io {

class Hdf5File {
 public:
  /// An empty file in memory; `name` is what errors call it.
  explicit Hdf5File(std::string name);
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

  /// The file's bytes as they would be on disk, written through `file`
  /// (not yet committed).
  void save(AtomicFile& file);

 private:
  void drop_attribute(const std::string& path, const std::string& name);
  void write_raw(const std::string& path, hid_t type, const void* data, const std::vector<std::size_t>& dims);
  [[noreturn]] void fail(const std::string& what) const;

  std::string name_;
  hid_t file_ = -1;
};

}  // namespace oobleck::io
