#pragma once
// What a scenario would allocate, against the machine's memory: refused
// before the allocation with the estimate, not ended later by bad_alloc.
#include <string>

namespace oobleck {

/// This machine's physical memory in bytes (0 when unknown).
double physical_memory_bytes();

/// Throws InputError when `bytes` exceed the machine's memory:
/// "<what> needs about X GiB, more than this machine's Y GiB; <remedy>".
void refuse_beyond_memory(double bytes, const std::string& what, const std::string& remedy);

}  // namespace oobleck
