#include "framework/core/Memory.hpp"

#include <unistd.h>

#include <sstream>

#include "framework/core/Error.hpp"

namespace oobleck {

double physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

void refuse_beyond_memory(double bytes, const std::string& what, const std::string& remedy) {
  const double memory = physical_memory_bytes();
  if (memory <= 0.0 || !(bytes > memory)) return;
  std::ostringstream m;
  m.precision(3);
  m << what << " needs about " << bytes / (1u << 30) << " GiB, more than this machine's " << memory / (1u << 30)
    << " GiB; " << remedy;
  throw InputError(m.str());
}

}  // namespace oobleck
