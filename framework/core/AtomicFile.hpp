#pragma once
// Write-then-rename: a file is written under a temporary name beside its
// final path and renamed only when complete, so a crash never leaves a
// truncated result under the final name.
#include <filesystem>

namespace oobleck {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path final_path);
  ~AtomicFile();  // removes the temporary if commit() was not reached
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::filesystem::path& temporary() const { return temporary_; }
  const std::filesystem::path& final_path() const { return final_; }
  /// Renames the temporary onto the final path (atomic on one file system).
  void commit();

 private:
  std::filesystem::path final_;
  std::filesystem::path temporary_;
  bool committed_ = false;
};

}  // namespace oobleck
