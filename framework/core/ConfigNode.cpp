#include "framework/core/ConfigNode.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <sstream>

#include "framework/core/Error.hpp"
#include "framework/core/Units.hpp"

namespace oobleck {
namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string listing(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string scalar_text(const YAML::Node& v) {
  if (v.IsScalar()) return v.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << v;
  return e.c_str();
}

long parse_integer(const std::string& s, bool& ok) {
  long value = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  ok = ec == std::errc() && ptr == s.data() + s.size();
  return value;
}

}  // namespace

std::string closest_name(std::string_view wrong, const std::vector<std::string>& valid) {
  std::string best;
  std::size_t best_distance = 3;
  for (const auto& v : valid) {
    const std::size_t d = edit_distance(wrong, v);
    if (d < best_distance) best_distance = d, best = v;
  }
  return best.empty() ? "" : "did you mean '" + best + "'? ";
}

ConfigNode::ConfigNode(const YAML::Node& node, const Schema& schema, std::string path,
                       std::shared_ptr<const ConfigSource> source, const Units* units)
    : original_(node), schema_(&schema), path_(std::move(path)), source_(std::move(source)), units_(units) {
  if (node && !node.IsNull() && !node.IsMap())
    throw InputError(where("") + ": " + (path_.empty() ? "the scenario" : path_) +
                     " must be a block of 'key: value' lines, but it is '" + scalar_text(node) + "'.");
  resolved_ = (node && node.IsMap()) ? YAML::Clone(node) : YAML::Node(YAML::NodeType::Map);

  std::vector<std::string> keys;
  for (const auto& p : schema.params()) keys.push_back(p.key);
  if (node && node.IsMap())
    for (const auto& item : node) {
      const std::string key = item.first.as<std::string>();
      const Param* p = schema.find(key);
      if (!p)
        throw InputError(where(key) + ": unknown key '" + this->path(key) + "'. " + closest_name(key, keys) +
                         (keys.empty() ? "This block takes no keys." : "Allowed keys: " + listing(keys) + "."));
      check(*p, item.second);
    }

  for (const auto& p : schema.params()) {
    if (given(p.key)) continue;
    if (p.required) throw InputError(where("") + ": missing required key '" + this->path(p.key) + "' (" + p.doc + ").");
    if (p.initial) resolved_[p.key] = YAML::Load(*p.initial);
  }
  for (const auto& p : schema.params()) {
    if (p.kind == ParamKind::Block && (given(p.key) || p.initial)) resolved_[p.key] = block(p.key).resolved();
    if (p.kind == ParamKind::BlockList && given(p.key)) {
      YAML::Node list(YAML::NodeType::Sequence);
      for (const auto& entry : blocks(p.key)) list.push_back(entry.resolved());
      resolved_[p.key] = list;
    }
  }
}

const Param& ConfigNode::param(std::string_view key) const {
  const Param* p = schema_->find(key);
  if (!p) throw std::logic_error("schema of '" + path_ + "' has no key '" + std::string(key) + "'");
  return *p;
}

YAML::Node ConfigNode::value(std::string_view key) const {
  const std::string k(key);
  if (!has(key)) fail(key, "is not set and has no default.");
  return resolved_[k];
}

bool ConfigNode::given(std::string_view key) const {
  return original_ && original_.IsMap() && original_[std::string(key)].IsDefined();
}

bool ConfigNode::has(std::string_view key) const {
  const YAML::Node v = resolved_[std::string(key)];
  return v.IsDefined() && !v.IsNull();
}

std::string ConfigNode::path(std::string_view key) const {
  if (key.empty()) return path_;
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

std::string ConfigNode::where(std::string_view key) const {
  const std::string full = path(key);
  for (const auto& o : source_->overridden)
    if (full == o || full.rfind(o + ".", 0) == 0) return "--set " + o;
  YAML::Mark mark = YAML::Mark::null_mark();
  if (!key.empty() && given(key)) mark = original_[std::string(key)].Mark();
  if (mark.is_null() && original_) mark = original_.Mark();
  if (mark.is_null() || mark.line < 0) return source_->file;
  return source_->file + ":" + std::to_string(mark.line + 1);
}

void ConfigNode::fail(std::string_view key, const std::string& message) const {
  throw InputError(where(key) + ": " + path(key) + " " + message);
}

void ConfigNode::check(const Param& p, const YAML::Node& v) const {
  const std::string text = scalar_text(v);
  auto refuse = [&](const std::string& why) { fail(p.key, "= '" + text + "' " + why); };
  auto real_value = [&](const std::string& s) {
    Quantity q;
    try {
      q = parse_quantity(s);
    } catch (const std::invalid_argument& e) {
      refuse(std::string("is not a number with an optional unit (") + e.what() + "); expected " +
             (p.dimension.dimensionless() ? "a plain number" : "a " + p.dimension.describe()) + ".");
    }
    (void)convert(q, p, s);  // checks the unit against the dimension and the scenario's unit system
    if (!p.in_range(q.value)) refuse("is out of range: it must be " + p.range_text() + " (" + p.doc + ").");
  };

  switch (p.kind) {
    case ParamKind::Real:
      if (!v.IsScalar()) refuse("must be a single number.");
      real_value(v.Scalar());
      break;
    case ParamKind::Integer: {
      bool ok = false;
      const long n = v.IsScalar() ? parse_integer(v.Scalar(), ok) : 0;
      if (!ok) refuse("must be a whole number.");
      if (!p.in_range(static_cast<double>(n))) refuse("is out of range: it must be " + p.range_text() + ".");
      break;
    }
    case ParamKind::Boolean: {
      bool b = false;
      if (!v.IsScalar() || !YAML::convert<bool>::decode(v, b)) refuse("must be true or false.");
      break;
    }
    case ParamKind::Text:
      if (!v.IsScalar()) refuse("must be text.");
      break;
    case ParamKind::Choice:
      if (!v.IsScalar() || std::find(p.choices.begin(), p.choices.end(), v.Scalar()) == p.choices.end())
        refuse("is not allowed. " + (v.IsScalar() ? closest_name(v.Scalar(), p.choices) : std::string()) +
               "Allowed: " + listing(p.choices) + ".");
      break;
    case ParamKind::Vector3:
      if (!v.IsSequence() || v.size() != 3) refuse("must be a list of three numbers [x, y, z].");
      for (const auto& e : v) {
        if (!e.IsScalar()) refuse("must be a list of three numbers [x, y, z].");
        real_value(e.Scalar());
      }
      break;
    case ParamKind::IntVector3:
      if (!v.IsSequence() || v.size() != 3) refuse("must be a list of three whole numbers [x, y, z].");
      for (const auto& e : v) {
        bool ok = false;
        const long n = e.IsScalar() ? parse_integer(e.Scalar(), ok) : 0;
        if (!ok) refuse("must be a list of three whole numbers [x, y, z].");
        if (!p.in_range(static_cast<double>(n)))
          refuse("has a component out of range: each must be " + p.range_text() + ".");
      }
      break;
    case ParamKind::TextList:
      if (!v.IsSequence()) refuse("must be a list, e.g. [a, b].");
      for (const auto& e : v)
        if (!e.IsScalar()) refuse("must be a list of names or paths.");
      break;
    case ParamKind::Block:
      ConfigNode(v, *p.block, path(p.key), source_, units_);
      break;
    case ParamKind::BlockList:
      if (!v.IsSequence()) refuse("must be a list of blocks, e.g. [{key: value}, {key: value}].");
      for (std::size_t i = 0; i < v.size(); ++i)
        ConfigNode(v[i], *p.block, path(p.key) + "[" + std::to_string(i) + "]", source_, units_);
      break;
  }
}

double ConfigNode::convert(const Quantity& q, const Param& p, const std::string& text) const {
  const std::string shown = "= '" + text + "' ";
  if (q.has_unit) {
    if (q.dimension != p.dimension)
      fail(p.key, shown + "has the unit of " + q.dimension.describe() + ", but it takes " +
                      (p.dimension.dimensionless() ? std::string("a plain number") : "a " + p.dimension.describe()) +
                      ".");
    if (p.dimension.dimensionless()) return q.value;
    if (p.needs_unit) return q.value;
    if (!units_ || !units_->physical())
      fail(p.key, shown +
                      "carries a unit, but this scenario is in lattice units (units.dx is not set). Give it in lattice "
                      "units without a unit, or set units.dx.");
    units_->note_rescaled(path(p.key), p.dimension);
    return units_->to_lattice(q.value, p.dimension);
  }
  if (p.dimension.dimensionless() || q.value == 0.0) return q.value;
  if (p.needs_unit || !units_)
    fail(p.key, shown + "needs a unit: it is a " + p.dimension.describe() + ", e.g. '" + std::to_string(q.value) + " " +
                    p.dimension.si() + "'.");
  if (units_->physical())
    fail(p.key, shown + "has no unit, but this scenario is in SI units (units.dx is set): write it with a unit of " +
                    p.dimension.describe() + ".");
  units_->note_rescaled(path(p.key), p.dimension);
  return units_->to_lattice(q.value, p.dimension);  // the identity unless Stokes-rescaled
}

double ConfigNode::real(std::string_view key) const {
  const Param& p = param(key);
  const YAML::Node v = value(key);
  return convert(parse_quantity(v.Scalar()), p, v.Scalar());
}

Quantity ConfigNode::quantity(std::string_view key) const { return parse_quantity(value(key).Scalar()); }

long ConfigNode::integer(std::string_view key) const {
  bool ok = false;
  return parse_integer(value(key).Scalar(), ok);
}

bool ConfigNode::boolean(std::string_view key) const { return value(key).as<bool>(); }

std::string ConfigNode::text(std::string_view key) const { return value(key).Scalar(); }

std::string ConfigNode::file_path(std::string_view key) const {
  const std::filesystem::path p(text(key));
  return (p.is_absolute() ? p : std::filesystem::path(source_->directory) / p).string();
}

Eigen::Vector3d ConfigNode::vector3(std::string_view key) const {
  const Param& p = param(key);
  const YAML::Node v = value(key);
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) out[i] = convert(parse_quantity(v[i].Scalar()), p, v[i].Scalar());
  return out;
}

std::array<int, 3> ConfigNode::int_vector3(std::string_view key) const {
  const YAML::Node v = value(key);
  std::array<int, 3> out{};
  for (int i = 0; i < 3; ++i) out[static_cast<std::size_t>(i)] = v[i].as<int>();
  return out;
}

std::vector<std::string> ConfigNode::text_list(std::string_view key) const {
  std::vector<std::string> out;
  if (!has(key)) return out;
  for (const auto& e : value(key)) out.push_back(e.Scalar());
  return out;
}

std::vector<ConfigNode> ConfigNode::blocks(std::string_view key) const {
  const Param& p = param(key);
  std::vector<ConfigNode> out;
  if (!given(key)) return out;
  const YAML::Node list = original_[std::string(key)];
  for (std::size_t i = 0; i < list.size(); ++i)
    out.emplace_back(list[i], *p.block, path(key) + "[" + std::to_string(i) + "]", source_, units_);
  return out;
}

ConfigNode ConfigNode::block(std::string_view key) const {
  const Param& p = param(key);
  const std::string k(key);
  return ConfigNode(given(key) ? original_[k] : YAML::Node(), *p.block, path(key), source_, units_);
}

}  // namespace oobleck
