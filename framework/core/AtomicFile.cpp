#include "framework/core/AtomicFile.hpp"

#include <unistd.h>

#include <system_error>

namespace oobleck {

AtomicFile::AtomicFile(std::filesystem::path final_path)
    : final_(std::move(final_path)),
      temporary_(final_.string() + ".tmp" + std::to_string(static_cast<long>(::getpid()))) {}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
  }
}

void AtomicFile::commit() {
  std::filesystem::rename(temporary_, final_);
  committed_ = true;
}

}  // namespace oobleck
