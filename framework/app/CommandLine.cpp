#include "framework/app/CommandLine.hpp"

#include <charconv>
#include <sstream>

#include "framework/core/Error.hpp"

namespace oobleck::app {

const char* const kUsage = R"(usage:
  oobleck run SCENARIO.yaml [--variant NAME] [--set key=value]... [--out DIR] [--threads N]
                            [--restart CHECKPOINT]
                                     NAME: one of the scenario's variants (its overlay applies before --set);
                                     continues from CHECKPOINT (<out>/<name>.checkpoint) when given
  oobleck check SCENARIO.yaml [--variant NAME] [--set key=value]...
                                     validate; print units, pipeline and the scenario's variants
  oobleck modules                                    registered modules and their parameters
  oobleck bench fluid [--size 64,128] [--threads 1,2] [--stencil D3Q19|D3Q27]
                      [--collision trt|bgk] [--precision double|float] [--seconds S] [--rounds N]
  oobleck bench coupling [--rounds N] [--precision double|float]   the paper's system: fluid alone vs with bodies
  oobleck bench contacts [--rounds STEPS] [--stability]   pair laws and sub-steps of the paper's system
                                                   (--stability: only where each strategy fails, untimed)
exit status: 0 success, 1 the run failed, 2 bad input, 128 + N stopped by signal N (checkpoint written)
)";

namespace {

/// Most threads a run may ask for.
constexpr int kMostThreads = 1024;

int to_int(const std::string& option, const std::string& text) {
  int v = 0;
  const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || p != text.data() + text.size() || v < 1)
    throw InputError("option " + option + " = '" + text + "': expected a positive whole number.");
  return v;
}

double to_positive(const std::string& option, const std::string& text) {
  double v = 0;
  const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || p != text.data() + text.size() || !(v > 0))
    throw InputError("option " + option + " = '" + text + "': expected a positive number.");
  return v;
}

std::vector<int> to_ints(const std::string& option, const std::string& text) {
  std::vector<int> out;
  std::stringstream s(text);
  for (std::string part; std::getline(s, part, ',');) out.push_back(to_int(option, part));
  return out;
}

}  // namespace

CommandLine parse_command_line(int argc, char** argv) {
  CommandLine cl;
  if (argc < 2) {
    cl.command = "help";
    return cl;
  }
  cl.command = argv[1];
  if (cl.command == "--help" || cl.command == "-h") cl.command = "help";
  if (cl.command == "--version") cl.command = "version";
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw InputError("option " + a + " needs a value.");
      return argv[++i];
    };
    if (a == "--set")
      cl.overrides.push_back(value());
    else if (a.rfind("--set=", 0) == 0)
      cl.overrides.push_back(a.substr(6));
    else if (a == "--variant") {
      if (!cl.variant.empty()) throw InputError("option --variant is given twice; a run models one variant.");
      cl.variant = value();
      if (cl.variant.empty()) throw InputError("option --variant needs a variant's name.");
    }
    else if (a == "--out")
      cl.out = value();
    else if (a == "--restart")
      cl.restart = value();
    else if (a == "--threads" && cl.command == "bench")
      cl.bench_threads = to_ints(a, value());
    else if (a == "--threads") {
      cl.threads = to_int(a, value());
      if (*cl.threads > kMostThreads)
        throw InputError("option --threads = " + std::to_string(*cl.threads) + ": at most " +
                         std::to_string(kMostThreads) + " threads (each needs its own scratch and stack).");
    }
    else if (a == "--size")
      cl.sizes = to_ints(a, value());
    else if (a == "--stencil")
      cl.stencil = value();
    else if (a == "--collision")
      cl.collision = value();
    else if (a == "--precision")
      cl.precision = value();
    else if (a == "--seconds")
      cl.seconds = to_positive(a, value());
    else if (a == "--rounds")
      cl.rounds = to_int(a, value());
    else if (a == "--stability")
      cl.stability_only = true;
    else if (a == "--help" || a == "-h")
      cl.command = "help";  // `oobleck run --help`: the usage, whatever came before
    else if (a.rfind("--", 0) == 0)
      throw InputError("unknown option '" + a + "'.\n" + kUsage);
    else
      cl.positional.push_back(a);
  }
  return cl;
}

}  // namespace oobleck::app
