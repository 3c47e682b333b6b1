#include "framework/core/Scenario.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <set>
#include <sstream>

#include "framework/core/Error.hpp"

namespace oobleck {
namespace {

/// Refuses, anywhere in the tree, a key that is not a plain scalar (YAML's
/// "? [a, b]: 1") and a key given twice in one block (YAML keeps both and
/// reads the first).
void check_keys(const YAML::Node& node, const std::string& path, const std::string& label) {
  if (node.IsSequence())
    for (std::size_t k = 0; k < node.size(); ++k) check_keys(node[k], path + "[" + std::to_string(k) + "]", label);
  if (!node.IsMap()) return;
  std::set<std::string> seen;
  for (const auto& entry : node) {
    const YAML::Mark mark = entry.first.Mark();
    const std::string where = label + ":" + std::to_string(mark.line + 1) + ": ";
    if (!entry.first.IsScalar())
      throw InputError(where + "a key in " + (path.empty() ? "the top level" : "'" + path + "'") +
                       " is not a plain name (a list or block used as a key); write 'name: value'.");
    const std::string key = entry.first.Scalar();
    const std::string full = path.empty() ? key : path + "." + key;
    if (!seen.insert(key).second)
      throw InputError(where + "'" + full + "' is given twice; give each key once.");
    check_keys(entry.second, full, label);
  }
}

YAML::Node parse(const std::string& text, const std::string& label) {
  try {
    YAML::Node root = YAML::Load(text);
    if (!root || root.IsNull()) return YAML::Node(YAML::NodeType::Map);
    if (!root.IsMap()) throw InputError(label + ": a scenario must be a block of 'key: value' lines at the top level.");
    check_keys(root, "", label);
    return root;
  } catch (const YAML::Exception& e) {
    throw InputError(label + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": malformed YAML: " + e.msg + ".");
  }
}

/// Largest scenario file read; a scenario is a page of YAML, not data.
constexpr std::uintmax_t kLargestScenario = 16u << 20;
/// Longest run name: it names files, and file systems allow 255 bytes.
constexpr std::size_t kLongestName = 200;
/// Longest variant name: it joins the run's name in file names.
constexpr std::size_t kLongestVariant = 64;

/// Whether `name` can name the run's files inside the output folder: a plain
/// file name of at most `longest` letters, digits and . _ + -, not starting with a dot.
bool plain_file_name(const std::string& name, std::size_t longest = kLongestName) {
  if (name.empty() || name.size() > longest || name.front() == '.') return false;
  for (const char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-' || c == '+')) return false;
  return true;
}

std::string line_of(const YAML::Node& node, const std::string& label) {
  return label + ":" + std::to_string(node.Mark().line + 1) + ": ";
}

/// Merges the overlay `overlay` into the block `target` (Scenario.hpp): a
/// block into a block key by key, null removes the key, anything else
/// replaces it. `path` is target's dotted path, `origin` the overlay's.
void merge(YAML::Node target, const YAML::Node& overlay, const std::string& path, const std::string& origin,
           const std::string& label) {
  for (const auto& entry : overlay) {
    const std::string key = entry.first.Scalar();
    const std::string full = path.empty() ? key : path + "." + key;
    const YAML::Node& value = entry.second;
    const YAML::Node& existing = target;  // read through const: a lookup must not insert the key
    const YAML::Node present = existing[key];
    if (path.empty() && key == "variants")
      throw InputError(line_of(entry.first, label) + origin + ": a variant cannot declare variants of its own.");
    if (value.IsNull()) {
      if (!present.IsDefined())
        throw InputError(line_of(entry.first, label) + origin + "." + full + ": null removes '" + full +
                         "', which the scenario does not set; a variant removes only what the scenario has.");
      target.remove(key);
    } else if (value.IsMap() && present.IsDefined() && present.IsMap()) {
      merge(present, value, full, origin, label);
    } else if (present.IsDefined()) {
      target[key] = value;
    } else {
      target.force_insert(entry.first, value);  // the overlay's key node: messages give its line
    }
  }
}

}  // namespace

Scenario Scenario::from_file(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                             const std::string& variant) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(file, error);
  if (error || !std::filesystem::exists(status))
    throw InputError("scenario '" + file.string() + "': cannot open the file (does it exist?).");
  if (!std::filesystem::is_regular_file(status))
    throw InputError("scenario '" + file.string() +
                     "': not a regular file (a folder, FIFO or device cannot be read as a scenario).");
  const std::uintmax_t size = std::filesystem::file_size(file, error);
  if (error || size > kLargestScenario)
    throw InputError("scenario '" + file.string() + "': " + std::to_string(size) + " bytes, more than the " +
                     std::to_string(kLargestScenario >> 20) + " MiB a scenario file may have.");
  std::ifstream in(file);
  if (!in) throw InputError("scenario '" + file.string() + "': cannot open the file (is it readable?).");
  std::stringstream text;
  text << in.rdbuf();
  auto source = std::make_shared<ConfigSource>();
  source->file = file.string();
  std::filesystem::path dir = file.parent_path();
  if (dir.empty()) dir = ".";
  source->directory = dir.string();
  return Scenario(parse(text.str(), file.string()), source, dir, overrides, variant);
}

Scenario Scenario::from_text(const std::string& yaml, const std::string& label,
                             const std::vector<std::string>& overrides, const std::filesystem::path& directory,
                             const std::string& variant) {
  auto source = std::make_shared<ConfigSource>();
  source->file = label;
  source->directory = directory.string();
  return Scenario(parse(yaml, label), source, directory, overrides, variant);
}

Scenario::Scenario(YAML::Node root, std::shared_ptr<ConfigSource> source, std::filesystem::path directory,
                   const std::vector<std::string>& overrides, const std::string& variant)
    : root_(std::move(root)), directory_(std::move(directory)) {
  choose_variant(variant, source->file);
  for (const auto& o : overrides) apply(o, *source);
  source_ = std::move(source);
}

void Scenario::choose_variant(const std::string& variant, const std::string& label) {
  const YAML::Node& root = root_;
  const YAML::Node declared = root["variants"];
  if (declared.IsDefined()) {
    if (!declared.IsMap() && !declared.IsNull())
      throw InputError(line_of(declared, label) +
                       "variants must be a block of 'name: {overlay}' entries, e.g. variants: {coulomb: {modules: "
                       "{critical_load: null, coulomb: {}}}}.");
    for (const auto& entry : declared) {
      const std::string name = entry.first.Scalar();
      if (!plain_file_name(name, kLongestVariant))
        throw InputError(line_of(entry.first, label) + "variants: '" + name + "' is not a plain name of at most " +
                         std::to_string(kLongestVariant) +
                         " letters, digits and . _ + -, not starting with a dot (it joins the run's file names).");
      if (!entry.second.IsMap() && !entry.second.IsNull())
        throw InputError(line_of(entry.second, label) + "variants." + name +
                         " must be a block of the keys it sets, e.g. {modules: {critical_load: null}}.");
      variants_.push_back(name);
    }
    root_.remove("variants");
  }
  if (variant.empty()) return;
  if (std::find(variants_.begin(), variants_.end(), variant) == variants_.end()) {
    std::string list;
    for (const auto& v : variants_) list += (list.empty() ? "" : ", ") + v;
    const std::string hint = closest_name(variant, variants_);
    throw InputError("--variant '" + variant + "': " + label +
                     (variants_.empty() ? " declares no variants (a top-level 'variants:' block names them)."
                                        : " declares " + list + "." + (hint.empty() ? "" : " " + hint)));
  }
  variant_ = variant;
  const YAML::Node overlay = declared[variant];
  if (overlay.IsNull()) return;
  variant_names_run_ = overlay["name"].IsDefined();
  merge(root_, overlay, "", "variants." + variant, label);
}

void Scenario::apply(const std::string& assignment, ConfigSource& source) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set '" + assignment + "': expected key.path=value, e.g. --set units.tau=0.8.");
  const std::string path = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw InputError("--set " + path + ": the value '" + assignment.substr(eq + 1) + "' is not valid YAML: " + e.msg +
                     ".");
  }
  std::vector<std::string> keys;
  std::stringstream parts(path);
  for (std::string k; std::getline(parts, k, '.');) {
    if (k.empty()) throw InputError("--set '" + assignment + "': empty key in '" + path + "'.");
    keys.push_back(k);
  }
  // yaml-cpp nodes are handles: reassigning `node` would overwrite, so walk with a list.
  std::vector<YAML::Node> chain{root_};
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    YAML::Node child = chain.back()[keys[i]];
    if (child.IsDefined() && !child.IsNull() && !child.IsMap())
      throw InputError("--set " + path + ": '" + keys[i] + "' holds a value, not a block of keys.");
    if (!child.IsDefined() || child.IsNull()) chain.back()[keys[i]] = YAML::Node(YAML::NodeType::Map);
    chain.push_back(chain.back()[keys[i]]);
  }
  chain.back()[keys.back()] = value;
  source.overridden.insert(path);
}

std::string Scenario::name() const {
  const std::string allowed = "a plain file name of at most " + std::to_string(kLongestName) +
                              " letters, digits and . _ + -, not starting with a dot (it names the run's files "
                              "inside the output folder)";
  if (root_["name"]) {
    if (!root_["name"].IsScalar()) throw InputError(source_->file + ": name: must be " + allowed + ".");
    const std::string name = root_["name"].Scalar();
    if (!plain_file_name(name))
      throw InputError(source_->file + ":" + std::to_string(root_["name"].Mark().line + 1) + ": name: '" + name +
                       "' is not " + allowed + ".");
    return with_variant(name);
  }
  const std::filesystem::path p(source_->file);
  const std::string stem = p.has_stem() ? p.stem().string() : std::string("scenario");
  if (!plain_file_name(stem))
    throw InputError(source_->file + ": the run is named after the file, '" + stem + "', which is not " + allowed +
                     "; give the scenario a name: key.");
  return with_variant(stem);
}

std::string Scenario::with_variant(const std::string& name) const {
  if (variant_.empty() || variant_names_run_) return name;
  const std::string joined = name + "-" + variant_;
  if (!plain_file_name(joined))
    throw InputError(source_->file + ": the run's name with its variant, '" + joined + "', is longer than " +
                     std::to_string(kLongestName) + " characters; give variants." + variant_ + " a name: key.");
  return joined;
}

}  // namespace oobleck
