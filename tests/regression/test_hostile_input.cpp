// Hostile scenarios generated from the shipped ones, in families, as a new
// user or an attacker would write them: every scalar replaced by a block, by
// a list, by a non-finite number, by an unknown or a wrong unit, by a word;
// an unknown key added to every block; the text cut short or made
// malformed. Each is handed to `oobleck check` (which builds the whole run
// and takes no step) and must be refused with exit 2 and a message naming
// the key or the file, within seconds (a CPU-time limit turns a hang into
// a failure), never with a crash. A word in a free-text key, or a cut that
// leaves valid YAML, may be accepted (exit 0) but must not crash; a number
// out of range may also be refused for what it leads to, naming that key.
#include <yaml-cpp/yaml.h>
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "tests/support/TestSupport.hpp"

using namespace oobleck;

namespace {

/// The shipped scenarios that `check` builds in a tenth of a second or so:
/// all but the paper's boxes, whose packings take a second each.
const std::vector<std::string> kScenarios = {
    "quickstart.yaml",
    "stokes_drag_shear.yaml",
    "granular/jamming_frictional.yaml",
    "granular/sheared_frictional.yaml",
    "validation/couette_walls.yaml",
    "validation/dilute_suspension_shear.yaml",
    "validation/jeffery_orbit.yaml",
    "validation/lees_edwards_couette.yaml",
    "validation/poiseuille.yaml",
    "validation/settling_sphere.yaml",
    "validation/shear_thickening.yaml",
    "validation/two_sphere_squeeze.yaml",
    "validation/water_shear.yaml",
};

struct Leaf {
  std::vector<std::string> path;  // keys from the root; a list's items by index
  std::string value;              // the scalar's text, empty for a list of scalars
};

bool scalar_list(const YAML::Node& n) {
  if (!n.IsSequence()) return false;
  for (const auto& item : n)
    if (!item.IsScalar()) return false;
  return true;
}

/// A shipped scenario, its scalars (and lists of scalars) and its blocks.
struct Shipped {
  YAML::Node root;
  std::vector<Leaf> leaves;
  std::vector<std::vector<std::string>> blocks;
};

/// Every scalar and every list of scalars below `node`, and every block's path.
void collect(const YAML::Node& node, std::vector<std::string>& path, std::vector<Leaf>& leaves,
             std::vector<std::vector<std::string>>& blocks) {
  if (node.IsMap()) {
    blocks.push_back(path);
    for (const auto& item : node) {
      path.push_back(item.first.Scalar());
      collect(item.second, path, leaves, blocks);
      path.pop_back();
    }
  } else if (node.IsSequence() && !scalar_list(node)) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      path.push_back(std::to_string(i));
      collect(node[i], path, leaves, blocks);
      path.pop_back();
    }
  } else if (node.IsScalar() || scalar_list(node)) {
    leaves.push_back({path, node.IsScalar() ? node.Scalar() : std::string()});
  }
}

Shipped shipped(const std::string& name) {
  Shipped s{YAML::LoadFile(test::scenario(name).string()), {}, {}};
  std::vector<std::string> path;
  collect(s.root, path, s.leaves, s.blocks);
  return s;
}

/// The node at `path` in `root` (a reference: assigning to it edits `root`).
YAML::Node at(YAML::Node root, const std::vector<std::string>& path) {
  YAML::Node n = root;
  for (const auto& key : path) {
    if (n.IsSequence())
      n.reset(n[std::stoul(key)]);
    else
      n.reset(n[key]);
  }
  return n;
}

/// The key a message must name for a change at `path`: its last key that is
/// not a list index.
std::string named_key(const std::vector<std::string>& path) {
  for (auto it = path.rbegin(); it != path.rend(); ++it)
    if (!it->empty() && !std::isdigit(static_cast<unsigned char>(it->front()))) return *it;
  return {};
}

std::string dump(const YAML::Node& n) {
  YAML::Emitter e;
  e << n;
  return std::string(e.c_str()) + "\n";
}

/// A number and its unit, split at the first space ("4 um" -> "4", "um").
std::pair<std::string, std::string> number_and_unit(const std::string& value) {
  const auto space = value.find(' ');
  if (space == std::string::npos) return {value, ""};
  return {value.substr(0, space), value.substr(space + 1)};
}

bool numeric(const std::string& text) {
  if (text.empty()) return false;
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

struct Case {
  std::string what;
  std::string yaml;
  std::string must_name;  // in the message of a refusal
  bool may_pass = false;  // a valid scenario may come out of it, or a refusal of what it leads to
};

/// A message names a key of the scenario: one of its blocks, dotted.
bool names_a_key(const std::string& message) {
  for (const char* block : {"units.", "fluid.", "domain.", "run.", "output.", "contacts.", "modules."})
    if (message.find(block) != std::string::npos) return true;
  return false;
}

/// Hands each case to `oobleck check`: exit 2 naming `must_name` (or exit 0
/// where allowed), within 30 s of CPU time, without a crash.
void check_refused(const std::string& family, const std::vector<Case>& cases) {
  REQUIRE(!cases.empty());
  int index = 0;
  for (const auto& c : cases) {
    const auto file = test::write_file("hostile/" + family + "/" + std::to_string(index++) + ".yaml", c.yaml);
    const auto r = test::run_oobleck("check " + file.string(), "ulimit -t 30; ");
    INFO(c.what << "\n--- scenario (" << file.string() << ") ---\n" << c.yaml << "--- output ---\n" << r.output);
    if (c.may_pass && r.status == 0) continue;
    CHECK(r.status == 2);
    if (r.status != 2) continue;
    CHECK_THAT(r.output, Catch::Contains("oobleck: error:"));
    // A value a key may take can still be refused for what it leads to (a
    // huge radius, for one, for the box it no longer fits): that refusal names
    // the key it concerns.
    if (c.may_pass && r.output.find(c.must_name) == std::string::npos)
      CHECK(names_a_key(r.output));
    else
      CHECK_THAT(r.output, Catch::Contains(c.must_name));
  }
}

/// One case for each scalar leaf of each scenario that `mutate` turns into
/// something else (it returns false to skip the leaf).
std::vector<Case> leaf_cases(const std::function<bool(const Leaf&, YAML::Node& leaf, Case& c)>& mutate) {
  std::vector<Case> cases;
  for (const auto& name : kScenarios) {
    const Shipped original = shipped(name);
    for (const Leaf& leaf : original.leaves) {
      const YAML::Node copy = YAML::Clone(original.root);
      YAML::Node target = at(copy, leaf.path);
      Case c;
      c.must_name = named_key(leaf.path);
      if (!mutate(leaf, target, c)) continue;
      std::string dotted;
      for (const auto& k : leaf.path) dotted += (dotted.empty() ? "" : ".") + k;
      c.what = name + ": " + dotted + " " + c.what;
      c.yaml = dump(copy);
      cases.push_back(c);
    }
  }
  return cases;
}

}  // namespace

TEST_CASE("hostile input: a block or a list where a value belongs is refused naming the key", "[hostile][cli]") {
  check_refused("wrong_type", leaf_cases([](const Leaf& leaf, YAML::Node& n, Case& c) {
                  if (leaf.path.front() == "name" || leaf.path.front() == "plugins") return false;
                  static int turn = 0;
                  n = YAML::Load(++turn % 2 ? "{hostile: 1}" : "[[1, 2], [3]]");
                  c.what = "replaced by a nested block or list";
                  return true;
                }));
}

TEST_CASE("hostile input: a non-finite number is refused naming the key", "[hostile][cli]") {
  check_refused("non_finite", leaf_cases([](const Leaf& leaf, YAML::Node& n, Case& c) {
                  const auto [number, unit] = number_and_unit(leaf.value);
                  if (!numeric(number)) return false;
                  static int turn = 0;
                  const char* bad[] = {"nan", ".inf", "-.inf", "1e999"};
                  const std::string value = bad[turn++ % 4];
                  n = unit.empty() ? value : value + " " + unit;
                  c.what = "= " + n.Scalar();
                  return true;
                }));
}

TEST_CASE("hostile input: zero, negative, huge and tiny numbers are refused or run, never crash", "[hostile][cli]") {
  check_refused("out_of_range", leaf_cases([](const Leaf& leaf, YAML::Node& n, Case& c) {
                  const auto [number, unit] = number_and_unit(leaf.value);
                  if (!numeric(number)) return false;
                  static int turn = 0;
                  const char* bad[] = {"0", "-1", "1e300", "1e-300", "-1e300", "4294967297"};
                  const std::string value = bad[turn++ % 6];
                  n = unit.empty() ? value : value + " " + unit;
                  c.what = "= " + n.Scalar();
                  c.may_pass = true;  // many keys take any of these
                  return true;
                }));
}

TEST_CASE("hostile input: an unknown or a wrong unit is refused naming the key", "[hostile][cli]") {
  check_refused("wrong_unit", leaf_cases([](const Leaf& leaf, YAML::Node& n, Case& c) {
                  const auto [number, unit] = number_and_unit(leaf.value);
                  if (!numeric(number) || unit.empty()) return false;
                  static int turn = 0;
                  const std::string other = unit.find("kg") == std::string::npos ? "kg" : "s";
                  n = number + " " + (turn++ % 2 ? "furlong" : other);
                  c.what = "= " + n.Scalar();
                  return true;
                }));
}

TEST_CASE("hostile input: a word where a number or a choice belongs is refused naming the key", "[hostile][cli]") {
  check_refused("word", leaf_cases([](const Leaf& leaf, YAML::Node& n, Case& c) {
                  if (leaf.path.front() == "name" || leaf.path.front() == "plugins") return false;
                  n = "hostile_word";
                  c.what = "= hostile_word";
                  // free text (a directory, a file) may take any word
                  c.may_pass = !numeric(number_and_unit(leaf.value).first);
                  return true;
                }));
}

TEST_CASE("hostile input: an unknown key in any block is refused naming it", "[hostile][cli]") {
  std::vector<Case> cases;
  for (const auto& name : kScenarios) {
    const Shipped original = shipped(name);
    for (const auto& block : original.blocks) {
      const YAML::Node copy = YAML::Clone(original.root);
      at(copy, block)["hostile_key"] = 1;
      cases.push_back({name + ": hostile_key added to block '" + named_key(block) + "'", dump(copy), "hostile_key"});
    }
  }
  check_refused("unknown_key", cases);
}

TEST_CASE("hostile input: malformed or truncated text is refused naming the file", "[hostile][cli]") {
  std::vector<Case> cases;
  for (const auto& name : kScenarios) {
    std::ifstream in(test::scenario(name));
    std::stringstream text;
    text << in.rdbuf();
    const std::string yaml = text.str();
    // Malformed: an unclosed flow list, a tab-indented line, a key with no name.
    cases.push_back({name + " + an unclosed list", yaml + "extra: [1, 2\n", ".yaml"});
    cases.push_back({name + " + a tab-indented line", yaml + "domain:\n\tcells: [4, 4, 4]\n", ".yaml"});
    cases.push_back({name + " + ': :'", yaml + ": :\n", ".yaml"});
    // Cut short after every sixth line: most cuts leave a scenario without a
    // module or a run length, some a valid one.
    std::size_t cut = 0;
    for (int line = 1; (cut = yaml.find('\n', cut + 1)) != std::string::npos; ++line)
      if (line % 6 == 0)
        cases.push_back({name + " cut after line " + std::to_string(line), yaml.substr(0, cut + 1), ".yaml", true});
    // Cut in the middle of a line.
    cases.push_back({name + " cut mid-line", yaml.substr(0, yaml.size() / 2), ".yaml", true});
  }
  check_refused("malformed", cases);
}
