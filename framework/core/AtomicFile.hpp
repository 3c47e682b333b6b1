#pragma once
// Write-then-rename: a file is written under a temporary name beside its
// final path, flushed to the disk and renamed only when complete, so that a
// crash, a kill or a full disk never leaves a truncated file under the final
// name, and the file it replaces stays intact until the rename.
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>

namespace oobleck {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path final_path);
  ~AtomicFile();  // removes the temporary if commit() was not reached
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::filesystem::path& temporary() const { return temporary_; }
  const std::filesystem::path& final_path() const { return final_; }
  /// Writes `parts` one after another as the temporary's whole content.
  void write(std::initializer_list<std::string_view> parts);
  /// Flushes the temporary to the disk (fsync) and renames it onto the final
  /// path (atomic on one file system).
  void commit();
  /// Whether `path` is the name of a temporary (`<final>.tmp<pid>`).
  static bool is_temporary(const std::filesystem::path& path);
  /// Throws RunError: the final file cannot be written, and why.
  [[noreturn]] void fail(const std::string& why) const;

 private:
  std::filesystem::path final_;
  std::filesystem::path temporary_;
  bool committed_ = false;
};

}  // namespace oobleck
