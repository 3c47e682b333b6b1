#include "framework/core/Quantity.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace oobleck {
namespace {

struct Symbol {
  std::string_view name;
  Unit unit;
};

// Units that take SI prefixes. "g" makes "kg" work as a prefixed gram.
constexpr std::array<Symbol, 9> kPrefixable{{
    {"m", {1.0, dim::length}},
    {"g", {1e-3, dim::mass}},
    {"s", {1.0, dim::time}},
    {"Pa", {1.0, dim::stress}},
    {"N", {1.0, dim::force}},
    {"J", {1.0, dim::energy}},
    {"P", {0.1, dim::dynamic_viscosity}},  // poise: cP is the rheologist's unit
    {"Hz", {1.0, dim::rate}},
    {"L", {1e-3, Dimension{3, 0, 0}}},
}};

// Units without prefixes, matched before prefix splitting ("min" is not milli-inch).
constexpr std::array<Symbol, 2> kPlain{{
    {"min", {60.0, dim::time}},
    {"h", {3600.0, dim::time}},
}};

struct Prefix {
  std::string_view text;
  double scale;
};
constexpr std::array<Prefix, 11> kPrefixes{{{"G", 1e9},
                                            {"M", 1e6},
                                            {"k", 1e3},
                                            {"c", 1e-2},
                                            {"m", 1e-3},
                                            {"u", 1e-6},
                                            {"\xC2\xB5", 1e-6},  // micro sign
                                            {"\xCE\xBC", 1e-6},  // Greek mu
                                            {"n", 1e-9},
                                            {"p", 1e-12},
                                            {"f", 1e-15}}};

bool find_symbol(std::string_view s, Unit& out) {
  for (const auto& p : kPlain)
    if (p.name == s) return out = p.unit, true;
  for (const auto& p : kPrefixable)
    if (p.name == s) return out = p.unit, true;
  for (const auto& prefix : kPrefixes) {
    if (s.size() <= prefix.text.size() || s.substr(0, prefix.text.size()) != prefix.text) continue;
    for (const auto& p : kPrefixable)
      if (p.name == s.substr(prefix.text.size())) {
        out = {prefix.scale * p.unit.scale, p.unit.dimension};
        return true;
      }
  }
  return false;
}

Unit power(Unit u, int p) { return {std::pow(u.scale, p), u.dimension.pow(p)}; }
Unit times(Unit a, Unit b) { return {a.scale * b.scale, a.dimension * b.dimension}; }

/// Recursive-descent reader of unit expressions:
///   product := ['/'] factor { ['*' | ' ' | '.'] factor | '/' factor }
///   factor  := '1' | '(' product ')' ['^' int] | symbol ['^' int]
class UnitReader {
 public:
  explicit UnitReader(std::string_view text) : text_(text) {}

  Unit read() {
    Unit u = product();
    skip_space();
    if (pos_ != text_.size()) fail("unexpected '" + std::string(text_.substr(pos_)) + "'");
    return u;
  }

 private:
  Unit product() {
    Unit result{};
    skip_space();
    bool first = true;
    while (pos_ < text_.size() && text_[pos_] != ')') {
      bool divide = false;
      if (text_[pos_] == '/') {
        divide = true;
        ++pos_;
      } else if (text_[pos_] == '*' || text_[pos_] == '.') {
        if (first) fail("expression starts with '" + std::string(1, text_[pos_]) + "'");
        ++pos_;
      }
      const Unit f = factor();
      result = times(result, divide ? power(f, -1) : f);
      first = false;
      skip_space();
    }
    if (first) fail("no unit");
    return result;
  }

  Unit factor() {
    skip_space();
    Unit u;
    if (pos_ < text_.size() && text_[pos_] == '1') {  // the "1" of "1/s"
      ++pos_;
      return u;
    }
    if (pos_ < text_.size() && text_[pos_] == '(') {
      ++pos_;
      u = product();
      if (pos_ >= text_.size() || text_[pos_] != ')') fail("missing ')'");
      ++pos_;
    } else {
      const std::size_t start = pos_;
      while (pos_ < text_.size() &&
             (std::isalpha(static_cast<unsigned char>(text_[pos_])) || static_cast<unsigned char>(text_[pos_]) >= 0x80))
        ++pos_;
      const std::string_view name = text_.substr(start, pos_ - start);
      if (name.empty()) fail("expected a unit symbol at '" + std::string(text_.substr(start)) + "'");
      if (!find_symbol(name, u)) fail("unknown unit '" + std::string(name) + "'");
    }
    if (pos_ < text_.size() && text_[pos_] == '^') {
      ++pos_;
      int exponent = 0;
      const char* begin = text_.data() + pos_;
      const auto [ptr, ec] = std::from_chars(begin, text_.data() + text_.size(), exponent);
      if (ec != std::errc()) fail("expected an integer power after '^'");
      pos_ += static_cast<std::size_t>(ptr - begin);
      u = power(u, exponent);
    }
    return u;
  }

  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }

  [[noreturn]] void fail(const std::string& why) const {
    throw std::invalid_argument("cannot read unit '" + std::string(text_) + "': " + why);
  }

  std::string_view text_;
  std::size_t pos_ = 0;
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

}  // namespace

Unit parse_unit(std::string_view text) { return UnitReader(trim(text)).read(); }

Quantity parse_quantity(std::string_view text) {
  const std::string_view s = trim(text);
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || ptr == s.data()) throw std::invalid_argument("'" + std::string(s) + "' is not a number");
  const std::string_view rest = trim(s.substr(static_cast<std::size_t>(ptr - s.data())));
  if (!std::isfinite(value)) throw std::invalid_argument("'" + std::string(s) + "' is not finite");
  if (rest.empty()) return {value, dim::none, false};
  const Unit u = parse_unit(rest);
  const double si = value * u.scale;
  if (!std::isfinite(si) || (si == 0.0 && value != 0.0))
    throw std::invalid_argument("'" + std::string(s) + "' is " + (si == 0.0 ? "too small" : "too large") +
                                " for a double once in SI units");
  return {si, u.dimension, true};
}

}  // namespace oobleck
