#include "framework/core/StateArchive.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>

#include "framework/core/AtomicFile.hpp"
#include "framework/core/Error.hpp"

namespace oobleck {
namespace {

constexpr std::string_view kMagic = "oobleck checkpoint 2\n";
constexpr std::string_view kFormerMagic = "oobleck checkpoint ";
/// The header after the magic line: payload byte count and checksum.
constexpr std::size_t kHeader = 2 * sizeof(std::uint64_t);

template <class T>
T read_number(const char* data, std::size_t& cursor) {
  T v{};
  std::memcpy(&v, data + cursor, sizeof(T));
  cursor += sizeof(T);
  return v;
}
template <class T>
T read_number(const std::vector<char>& data, std::size_t& cursor) {
  return read_number<T>(data.data(), cursor);
}

/// 64-bit checksum of the payload, eight bytes a step (FNV-1a's prime with a
/// shift folding the high bits back): any changed, lost or added byte changes
/// it but with probability 2^-64.
std::uint64_t checksum(const char* data, std::size_t size) {
  std::uint64_t h = 0xcbf29ce484222325ull ^ size;
  std::size_t k = 0;
  for (; k + 8 <= size; k += 8) {
    std::uint64_t word;
    std::memcpy(&word, data + k, 8);
    h = (h ^ word) * 0x100000001b3ull;
    h ^= h >> 29;
  }
  for (; k < size; ++k) h = (h ^ static_cast<unsigned char>(data[k])) * 0x100000001b3ull;
  return h ^ (h >> 32);
}

}  // namespace

StateArchive StateArchive::read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("checkpoint '" + path.string() + "' cannot be opened.");
  StateArchive a;
  a.loading_ = true;
  a.source_ = path.string();
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
    throw InputError("checkpoint '" + path.string() + "' is not a regular file.");
  std::vector<char> file(std::istreambuf_iterator<char>(in), (std::istreambuf_iterator<char>()));
  const std::string_view head(file.data(), std::min(file.size(), kMagic.size()));
  if (head != kMagic) {
    if (head.substr(0, std::min(head.size(), kFormerMagic.size())) == kFormerMagic && head.size() == kMagic.size())
      throw InputError("checkpoint '" + path.string() + "' is of another format ('" +
                       std::string(head.substr(0, head.size() - 1)) + "'; this oobleck reads '" +
                       std::string(kMagic.substr(0, kMagic.size() - 1)) + "'): rerun from the start.");
    throw InputError("'" + path.string() + "' is not an oobleck checkpoint (it does not start with '" +
                     std::string(kMagic.substr(0, kMagic.size() - 1)) + "').");
  }
  if (file.size() < kMagic.size() + kHeader)
    throw InputError("checkpoint '" + path.string() + "' is truncated in its header.");
  std::size_t cursor = kMagic.size();
  const auto payload = read_number<std::uint64_t>(file, cursor);
  const auto sum = read_number<std::uint64_t>(file, cursor);
  const std::size_t present = file.size() - cursor;
  if (payload != present)
    throw InputError("checkpoint '" + path.string() + "' is damaged: its header announces " + std::to_string(payload) +
                     " bytes of state, the file holds " + std::to_string(present) +
                     (present < payload ? " (truncated)." : " (bytes appended)."));
  if (checksum(file.data() + cursor, present) != sum)
    throw InputError("checkpoint '" + path.string() +
                     "' is damaged: its checksum does not match its contents (a changed byte); it cannot be "
                     "restarted from.");
  a.data_.assign(file.begin() + static_cast<std::ptrdiff_t>(cursor), file.end());
  a.cursor_ = 0;
  return a;
}

void StateArchive::write(const std::filesystem::path& path) const {
  const std::uint64_t header[2] = {static_cast<std::uint64_t>(data_.size()), checksum(data_.data(), data_.size())};
  AtomicFile file(path);
  file.write({kMagic, {reinterpret_cast<const char*>(header), sizeof(header)}, {data_.data(), data_.size()}});
  file.commit();
}

void StateArchive::refuse_text(std::string_view name, const std::string& what) const {
  throw InputError("checkpoint '" + source_ + "': record '" + prefix_ + std::string(name) + "' " + what +
                   "; it is damaged or was not written by this scenario.");
}

std::size_t StateArchive::peek_size(std::string_view name) const {
  const std::string full = prefix_ + std::string(name);
  std::size_t cursor = cursor_;
  if (cursor + sizeof(std::uint32_t) > data_.size())
    throw InputError("checkpoint '" + source_ + "' ends before record '" + full + "'.");
  const auto length = read_number<std::uint32_t>(data_, cursor);
  if (cursor + length + sizeof(std::uint64_t) > data_.size())
    throw InputError("checkpoint '" + source_ + "' is truncated at record '" + full + "'.");
  const std::string_view found(data_.data() + cursor, length);
  if (found != full)
    throw InputError("checkpoint '" + source_ + "' holds record '" + std::string(found) +
                     "' where this scenario expects '" + full +
                     "': it was written by a different scenario or version.");
  cursor += length;
  const auto count = read_number<std::uint64_t>(data_, cursor);
  if (count > data_.size() - cursor)
    throw InputError("checkpoint '" + source_ + "': record '" + full + "' announces " + std::to_string(count) +
                     " bytes, more than the " + std::to_string(data_.size() - cursor) + " left in the file.");
  return count;
}

void StateArchive::bytes(std::string_view name, void* data, std::size_t size) {
  const std::string full = prefix_ + std::string(name);
  if (!loading_) {
    const auto length = static_cast<std::uint32_t>(full.size());
    const auto count = static_cast<std::uint64_t>(size);
    const char* l = reinterpret_cast<const char*>(&length);
    const char* c = reinterpret_cast<const char*>(&count);
    data_.insert(data_.end(), l, l + sizeof(length));
    data_.insert(data_.end(), full.begin(), full.end());
    data_.insert(data_.end(), c, c + sizeof(count));
    data_.insert(data_.end(), static_cast<const char*>(data), static_cast<const char*>(data) + size);
    return;
  }
  const std::size_t stored = peek_size(name);
  cursor_ += sizeof(std::uint32_t) + full.size() + sizeof(std::uint64_t);
  if (stored != size)
    throw InputError("checkpoint '" + source_ + "': record '" + full + "' holds " + std::to_string(stored) +
                     " bytes where this scenario needs " + std::to_string(size) +
                     " (a different box, body count or module set).");
  if (cursor_ + size > data_.size()) throw InputError("checkpoint '" + source_ + "' is truncated at '" + full + "'.");
  if (size > 0) std::memcpy(data, data_.data() + cursor_, size);  // an empty record may have no storage
  cursor_ += size;
}

bool StateArchive::next_is(std::string_view name) const {
  std::size_t cursor = cursor_;
  if (cursor + sizeof(std::uint32_t) > data_.size()) return false;
  const auto length = read_number<std::uint32_t>(data_, cursor);
  if (cursor + length > data_.size()) return false;
  return std::string_view(data_.data() + cursor, length) == prefix_ + std::string(name);
}

void StateArchive::text(std::string_view name, std::string& s) {
  std::vector<char> chars(s.begin(), s.end());
  vector(name, chars);
  if (loading_) s.assign(chars.begin(), chars.end());
}

}  // namespace oobleck
