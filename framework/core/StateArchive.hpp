#pragma once
// A checkpoint: the run's state as a sequence of named binary records, written
// and read by the same code. Each owner of state has one `archive(StateArchive&)`
// that names its fields in order; the archive copies them out when saving and
// back in when loading, so what is saved and what is restored cannot drift
// apart. Records are raw bytes of trivially copyable data (doubles, Eigen
// fixed-size types, structs of them): a checkpoint restores bit for bit on the
// machine and build that wrote it, which is what restart needs. (Plain data
// here: standard layout and trivially destructible, as Eigen's fixed-size
// types are, though std::is_trivially_copyable refuses them.)
//
// Format: the line "oobleck checkpoint 2\n", uint64 payload byte count,
// uint64 checksum of the payload, then the payload, per record
//   uint32 name length, name, uint64 byte count, bytes.
// Reading refuses another format, a payload of another length (truncated or
// with bytes appended) and a checksum mismatch (a damaged byte); loading
// checks each record's name and size against what the code expects and
// names the first mismatch.
#include <cstdint>
#include <filesystem>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace oobleck {

template <class T>
concept PlainData = std::is_standard_layout_v<T> && std::is_trivially_destructible_v<T>;

class StateArchive {
 public:
  /// An empty archive to save into.
  StateArchive() = default;
  /// Reads a checkpoint file to load from; throws InputError if it is not one.
  static StateArchive read(const std::filesystem::path& path);
  /// Writes the saved records atomically (a temporary name, then renamed).
  void write(const std::filesystem::path& path) const;

  bool loading() const { return loading_; }

  /// One value.
  template <PlainData T>
  void value(std::string_view name, T& v) {
    bytes(name, &v, sizeof(T));
  }
  /// A vector; resized when loading.
  template <PlainData T>
  void vector(std::string_view name, std::vector<T>& v) {
    if (loading_) v.resize(peek_size(name) / sizeof(T));
    bytes(name, v.data(), v.size() * sizeof(T));
  }
  /// A fixed block of memory, `size` bytes, whose size must match on loading.
  void block(std::string_view name, void* data, std::size_t size) { bytes(name, data, size); }
  /// A string.
  void text(std::string_view name, std::string& s);
  /// Loading: whether the next record is `name` (in the current scope), for
  /// records a later version adds (a time-series column).
  bool next_is(std::string_view name) const;

  /// Prefix for the names of the following records ("bodies."), for messages.
  void scope(std::string prefix) { prefix_ = std::move(prefix); }

  /// Throws InputError: the loaded record `name` (in the current scope) is
  /// inconsistent, `what...` (streamed) says how. For checks of indices and
  /// counts that a checksum cannot make: a checkpoint written by a faulty or
  /// foreign tool.
  template <class... What>
  [[noreturn]] void refuse(std::string_view name, const What&... what) const {
    std::ostringstream s;
    (s << ... << what);
    refuse_text(name, s.str());
  }

 private:
  [[noreturn]] void refuse_text(std::string_view name, const std::string& what) const;
  void bytes(std::string_view name, void* data, std::size_t size);
  std::size_t peek_size(std::string_view name) const;

  bool loading_ = false;
  std::string source_;  // file name, for messages
  std::string prefix_;
  std::vector<char> data_;
  std::size_t cursor_ = 0;
};

}  // namespace oobleck
