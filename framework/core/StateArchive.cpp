#include "framework/core/StateArchive.hpp"

#include <cstring>
#include <fstream>
#include <iterator>

#include "framework/core/Error.hpp"
#include "framework/io/AtomicFile.hpp"

namespace oobleck {
namespace {

constexpr std::string_view kMagic = "oobleck checkpoint 1\n";

template <class T>
T read_number(const std::vector<char>& data, std::size_t& cursor) {
  T v{};
  std::memcpy(&v, data.data() + cursor, sizeof(T));
  cursor += sizeof(T);
  return v;
}

}  // namespace

StateArchive StateArchive::read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("checkpoint '" + path.string() + "' cannot be opened.");
  StateArchive a;
  a.loading_ = true;
  a.source_ = path.string();
  a.data_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (a.data_.size() < kMagic.size() || std::string_view(a.data_.data(), kMagic.size()) != kMagic)
    throw InputError("'" + path.string() + "' is not an oobleck checkpoint (it does not start with '" +
                     std::string(kMagic.substr(0, kMagic.size() - 1)) + "').");
  a.cursor_ = kMagic.size();
  return a;
}

void StateArchive::write(const std::filesystem::path& path) const {
  io::AtomicFile file(path);
  {
    std::ofstream out(file.temporary(), std::ios::binary | std::ios::trunc);
    out.write(kMagic.data(), static_cast<std::streamsize>(kMagic.size()));
    out.write(data_.data(), static_cast<std::streamsize>(data_.size()));
    out.close();
    if (!out) throw RunError("cannot write the checkpoint '" + file.temporary().string() + "'");
  }
  file.commit();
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
  return read_number<std::uint64_t>(data_, cursor);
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
  std::memcpy(data, data_.data() + cursor_, size);
  cursor_ += size;
}

void StateArchive::text(std::string_view name, std::string& s) {
  std::vector<char> chars(s.begin(), s.end());
  vector(name, chars);
  if (loading_) s.assign(chars.begin(), chars.end());
}

}  // namespace oobleck
