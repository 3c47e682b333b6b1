#include "framework/core/AtomicFile.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "framework/core/Error.hpp"

namespace oobleck {
namespace {

/// The system's reason for the last failed call, with "disk full" spelled out.
std::string reason(int error) {
  if (error == EFBIG || error == ENOSPC || error == EDQUOT)
    return std::string(std::strerror(error)) + ": the disk or the file-size limit is full";
  return std::strerror(error);
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path final_path)
    : final_(std::move(final_path)),
      temporary_(final_.string() + ".tmp" + std::to_string(static_cast<long>(::getpid()))) {}

bool AtomicFile::is_temporary(const std::filesystem::path& path) {
  const std::string name = path.filename().string();
  const auto tmp = name.rfind(".tmp");
  return tmp != std::string::npos && tmp + 4 < name.size() &&
         name.find_first_not_of("0123456789", tmp + 4) == std::string::npos;
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
  }
}

void AtomicFile::fail(const std::string& why) const {
  throw RunError("cannot write '" + final_.string() + "' (" + why + ")" +
                 (std::filesystem::exists(final_) ? "; the previous file is kept" : ""));
}

void AtomicFile::write(std::initializer_list<std::string_view> parts) {
  const int fd = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(reason(errno));
  for (std::string_view part : parts) {
    while (!part.empty()) {
      const ssize_t n = ::write(fd, part.data(), part.size());
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        const int error = n < 0 ? errno : ENOSPC;
        ::close(fd);
        fail(reason(error));
      }
      part.remove_prefix(static_cast<std::size_t>(n));
    }
  }
  if (::close(fd) != 0) fail(reason(errno));
}

void AtomicFile::commit() {
  const int fd = ::open(temporary_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail(reason(errno));
  const bool synced = ::fsync(fd) == 0;
  const int error = errno;
  ::close(fd);
  if (!synced) fail(reason(error));
  std::error_code ec;
  std::filesystem::rename(temporary_, final_, ec);
  if (ec) fail(ec.message());
  committed_ = true;
}

}  // namespace oobleck
