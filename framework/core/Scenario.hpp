#pragma once
// A scenario as read from YAML, with its chosen variant and the --set
// overrides applied, before validation. Validation happens where the blocks
// are used (Run, modules).
//
// Variants are named overlays declared under the top-level `variants` key:
//   variants:
//     stokes_drag: {modules: {fluid_lbm: null, coupling_nt: null, coupling_stokes_drag: {}}}
//     coulomb: {modules: {critical_load: null, coulomb: {}}}
// An overlay merges into the scenario block by block: a block merges key by
// key, any other value replaces what is there, and null removes the key or
// module (its default then applies). The --set overrides come after it.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "framework/core/ConfigNode.hpp"

namespace oobleck {

class Scenario {
 public:
  /// Reads a YAML file. Malformed YAML throws InputError with file, line and column.
  /// `variant` names one of its variants ("" for none); an unknown one throws InputError.
  static Scenario from_file(const std::filesystem::path& file, const std::vector<std::string>& overrides = {},
                            const std::string& variant = "");
  /// Reads YAML text; `label` names it in messages, `directory` anchors relative paths.
  static Scenario from_text(const std::string& yaml, const std::string& label,
                            const std::vector<std::string>& overrides = {},
                            const std::filesystem::path& directory = std::filesystem::current_path(),
                            const std::string& variant = "");

  const YAML::Node& root() const { return root_; }
  std::shared_ptr<const ConfigSource> source() const { return source_; }
  /// Directory of the scenario file: relative plugin paths start here.
  const std::filesystem::path& directory() const { return directory_; }
  /// The `name` key, else the file's stem; with a variant that sets no name
  /// of its own, "<name>-<variant>", so that variants' runs keep apart.
  std::string name() const;
  /// The chosen variant, "" when none was.
  const std::string& variant() const { return variant_; }
  /// The variants the scenario declares, in the file's order.
  const std::vector<std::string>& variants() const { return variants_; }

 private:
  Scenario(YAML::Node root, std::shared_ptr<ConfigSource> source, std::filesystem::path directory,
           const std::vector<std::string>& overrides, const std::string& variant);
  void choose_variant(const std::string& variant, const std::string& label);
  void apply(const std::string& assignment, ConfigSource& source);
  std::string with_variant(const std::string& name) const;

  YAML::Node root_;
  std::string variant_;
  std::vector<std::string> variants_;
  bool variant_names_run_ = false;  // the chosen overlay sets `name`
  std::shared_ptr<const ConfigSource> source_;
  std::filesystem::path directory_;
};

}  // namespace oobleck
