#include "omnisteer/sweep/sweep_file.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "omnisteer/scenario/yaml_reader.h"
#include "omnisteer/sim/scenario_file.h"
#include "omnisteer/sweep/key_path.h"
#include "omnisteer/sweep/variants.h"

namespace omnisteer::sweep {

namespace fs = std::filesystem;

std::string FormatCell(double value) {
  char buf[64];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, value);
  if (ec != std::errc()) return "nan";
  return std::string(buf, ptr);
}

std::vector<double> GridValues(double start, double stop, int count, bool log) {
  std::vector<double> out;
  if (count <= 0) return out;
  if (count == 1) return {start};
  for (int i = 0; i < count; ++i) {
    const double f = static_cast<double>(i) / static_cast<double>(count - 1);
    // linear: multiply before dividing, so a grid of whole numbers is whole numbers
    double v = log ? std::exp(std::log(start) + f * (std::log(stop) - std::log(start)))
                   : start + (stop - start) * static_cast<double>(i) / static_cast<double>(count - 1);
    // exact ends, whatever the rounding inside
    if (i == 0) v = start;
    if (i == count - 1) v = stop;
    out.push_back(v);
  }
  return out;
}

namespace {

constexpr int kMaxValues = 1'000'000;

std::string Where(const YamlReader& r, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return r.file();
  return r.file() + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

std::string FlowText(const YAML::Node& node) {
  YAML::Emitter e;
  e << YAML::Flow << node;
  return e.c_str();
}

SweepValue NumberValue(double v) {
  const std::string text = FormatCell(v);
  return {text, text};
}

// FNV-1a of the key: the random stream of a variation does not depend on its position
std::uint64_t KeyStream(const std::string& key) {
  std::uint64_t h = 1469598103934665603ULL;
  for (char c : key) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return h;
}

void ReadValues(YamlReader& r, const YAML::Node& node, const std::string& path, Variation& v) {
  if (!r.ExpectSequence(node, path)) return;
  if (node.size() == 0) r.Report(node, path, "found an empty list, expected at least one value");
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node item = node[i];
    if (item.IsScalar()) {
      v.values.push_back({FlowText(item), item.Scalar()});
    } else if (item.IsNull()) {
      r.Report(item, YamlReader::Index(path, i), "found an empty value, expected a value");
    } else {
      const std::string text = FlowText(item);
      v.values.push_back({text, text});
    }
  }
}

void ReadGrid(YamlReader& r, const YAML::Node& node, const std::string& path, Variation& v) {
  if (!r.ExpectMap(node, path)) return;
  r.CheckKeys(node, path, {"start", "stop", "count", "spacing"});
  constexpr NumberRule kAny{.min_inclusive = -1e15, .max_inclusive = 1e15};
  const auto start = r.RequiredNumber(node, "start", path, kAny);
  const auto stop = r.RequiredNumber(node, "stop", path, kAny);
  const auto count = r.Integer(node, "count", path, 1, kMaxValues, true);
  const std::string spacing = r.String(node, "spacing", path, {"linear", "log"}).value_or("linear");
  if (!start || !stop || !count) return;
  const bool log = spacing == "log";
  if (log && !(*start > 0.0 && *stop > 0.0)) {
    r.Report(node, YamlReader::Join(path, "spacing"),
             "log spacing needs start > 0 and stop > 0, found start " + FormatCell(*start) +
                 ", stop " + FormatCell(*stop));
    return;
  }
  for (double x : GridValues(*start, *stop, static_cast<int>(*count), log)) {
    v.values.push_back(NumberValue(x));
  }
}

void ReadRandom(YamlReader& r, const YAML::Node& node, const std::string& path,
                std::uint64_t seed, Variation& v) {
  if (!r.ExpectMap(node, path)) return;
  r.CheckKeys(node, path, {"distribution", "min", "max", "mean", "std", "count", "integer"});
  constexpr NumberRule kAny{.min_inclusive = -1e15, .max_inclusive = 1e15};
  const std::string dist =
      r.String(node, "distribution", path, {"uniform", "normal", "log_uniform"}, true)
          .value_or("uniform");
  const auto count = r.Integer(node, "count", path, 1, kMaxValues, true);
  const bool integer = r.Bool(node, "integer", path).value_or(false);
  std::optional<double> lo;
  std::optional<double> hi;
  std::optional<double> mean;
  std::optional<double> std_dev;
  if (dist == "normal") {
    mean = r.RequiredNumber(node, "mean", path, kAny);
    std_dev = r.RequiredNumber(node, "std", path, {.min_inclusive = 0.0, .max_inclusive = 1e15});
    lo = r.Number(node, "min", path, kAny);
    hi = r.Number(node, "max", path, kAny);
  } else {
    lo = r.RequiredNumber(node, "min", path, kAny);
    hi = r.RequiredNumber(node, "max", path, kAny);
    for (const char* k : {"mean", "std"}) {
      if (YamlReader::Has(node, k)) {
        r.Report(node[k], YamlReader::Join(path, k), "applies to distribution: normal only");
      }
    }
  }
  if (lo && hi && !(*lo <= *hi)) {
    r.Report(node["max"], YamlReader::Join(path, "max"),
             "must be >= min (" + FormatCell(*lo) + "), found " + FormatCell(*hi));
    return;
  }
  if (dist == "log_uniform" && lo && !(*lo > 0.0)) {
    r.Report(node["min"], YamlReader::Join(path, "min"),
             "log_uniform needs min > 0, found " + FormatCell(*lo));
    return;
  }
  if (!count || (dist == "normal" ? !(mean && std_dev) : !(lo && hi))) return;
  const std::uint64_t stream = KeyStream(v.key);
  for (long long i = 0; i < *count; ++i) {
    const auto index = static_cast<std::uint64_t>(i);
    double x = 0.0;
    if (dist == "uniform") {
      const double u = UniformUnit(seed, stream, index);
      // integer: every integer of [min, max] equally likely
      x = integer ? std::floor(std::ceil(*lo) + u * (std::floor(*hi) - std::ceil(*lo) + 1.0))
                  : *lo + u * (*hi - *lo);
    } else if (dist == "log_uniform") {
      const double u = UniformUnit(seed, stream, index);
      x = std::exp(std::log(*lo) + u * (std::log(*hi) - std::log(*lo)));
    } else {
      x = *mean + *std_dev * StandardNormal(seed, stream, index);
      if (lo) x = std::max(x, *lo);
      if (hi) x = std::min(x, *hi);
    }
    if (integer) x = std::round(x);
    v.values.push_back(NumberValue(x));
  }
}

// The base scenario read on its own, its problems added to the sweep file's: those no variant
// can mend (a file that is not YAML, an unknown key) always; the others only when the sweep file
// has problems of its own (run 0 is then not built: CheckVariationKeys does not run). A problem
// at, above or below a varied key is left out: the variants set that key.
void AddBaseScenarioProblems(YamlReader& r, const SweepSpec& spec) {
  const bool sweep_has_problems = !r.diagnostics().empty();
  std::vector<Problem> problems;
  try {
    (void)sim::ReadScenarioYaml(spec.base_text, spec.base_file.string(),
                                spec.base_file.parent_path());
  } catch (const InputError& e) {
    problems = e.problems();
  }
  if (problems.empty()) return;
  bool readable = CheckUtf8Text(spec.base_text, spec.base_file.string()) == std::nullopt;
  if (readable) {
    try {
      (void)YAML::Load(spec.base_text);
    } catch (const YAML::Exception&) {
      readable = false;
    }
  }
  for (Problem p : problems) {
    bool varied = false;
    for (const Variation& v : spec.variations) {
      varied = varied || IsAtOrBelow(p.key_path, v.key) || IsAtOrBelow(v.key, p.key_path);
    }
    const bool unknown_key = p.message.rfind("unknown key", 0) == 0;
    if (readable && (varied || !(unknown_key || sweep_has_problems))) continue;
    p.message = "in the base scenario: " + p.message;
    r.diagnostics().Add(std::move(p));
  }
}

SweepSpec Read(YamlReader& r, const fs::path& base_dir) {
  SweepSpec spec;
  spec.file = r.file();
  const YAML::Node& root = r.root();
  if (!r.ExpectMap(root, "")) r.diagnostics().ThrowIfAny();
  r.CheckKeys(root, "", {"name", "description", "base", "seed", "seeds", "variations"});
  const std::string stem = fs::path(r.file()).stem().string();
  spec.name = r.String(root, "name", "").value_or(stem.empty() ? "sweep" : stem);
  (void)r.String(root, "description", "");
  if (auto s = r.Integer(root, "seed", "", 0, (1LL << 53))) spec.seed = static_cast<std::uint64_t>(*s);
  spec.seeds = r.String(root, "seeds", "", {"base", "per_run"}).value_or("base") == "per_run"
                   ? SeedMode::kPerRun
                   : SeedMode::kBase;

  bool base_read = false;
  if (auto base = r.String(root, "base", "", {}, true)) {
    spec.base_file = fs::path(*base).is_absolute() ? fs::path(*base) : base_dir / *base;
    std::ifstream in(spec.base_file, std::ios::binary);
    if (!in) {
      r.Report(root["base"], "base",
               "cannot open the base scenario " + spec.base_file.string() +
                   " (a scenario file, relative to the sweep file)");
    } else {
      std::stringstream buffer;
      buffer << in.rdbuf();
      spec.base_text = buffer.str();
      base_read = true;
    }
  }

  std::map<std::string, std::size_t> group_first;  // group name -> its dimension
  if (YamlReader::Has(root, "variations")) {
    const YAML::Node list = root["variations"];
    if (r.ExpectSequence(list, "variations")) {
      for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string p = YamlReader::Index("variations", i);
        const YAML::Node item = list[i];
        if (!r.ExpectMap(item, p)) continue;
        r.CheckKeys(item, p, {"key", "values", "grid", "random", "group"});
        Variation v;
        v.key = r.String(item, "key", p, {}, true).value_or("");
        v.where = Where(r, item["key"].IsDefined() ? item["key"] : item);
        if (!v.key.empty()) {
          std::string error;
          if (!ParseKeyPath(v.key, &error)) r.Report(item["key"], YamlReader::Join(p, "key"), error);
          for (const Variation& other : spec.variations) {
            if (other.key == v.key) {
              r.Report(item["key"], YamlReader::Join(p, "key"),
                       "found '" + v.key + "' a second time (first at " + other.where +
                           "), expected each key once");
            }
          }
        }
        v.group = r.String(item, "group", p).value_or("");
        int forms = 0;
        for (const char* k : {"values", "grid", "random"}) forms += YamlReader::Has(item, k) ? 1 : 0;
        if (forms != 1) {
          r.Report(item, p,
                   "found " + std::to_string(forms) +
                       " of values, grid, random, expected exactly one");
        } else if (YamlReader::Has(item, "values")) {
          ReadValues(r, item["values"], YamlReader::Join(p, "values"), v);
        } else if (YamlReader::Has(item, "grid")) {
          ReadGrid(r, item["grid"], YamlReader::Join(p, "grid"), v);
        } else {
          ReadRandom(r, item["random"], YamlReader::Join(p, "random"), spec.seed, v);
        }
        const std::size_t index = spec.variations.size();
        if (v.group.empty()) {
          spec.dimensions.push_back({index});
        } else if (auto it = group_first.find(v.group); it == group_first.end()) {
          group_first[v.group] = spec.dimensions.size();
          spec.dimensions.push_back({index});
        } else {
          const Variation& first = spec.variations[spec.dimensions[it->second].front()];
          if (!v.values.empty() && !first.values.empty() &&
              first.values.size() != v.values.size()) {
            r.Report(item, p,
                     "group '" + v.group + "': found " + std::to_string(v.values.size()) +
                         " values, expected " + std::to_string(first.values.size()) +
                         " like the group's first member " + first.key + " (" + first.where + ")");
          }
          spec.dimensions[it->second].push_back(index);
        }
        spec.variations.push_back(std::move(v));
      }
    }
  }
  if (base_read) AddBaseScenarioProblems(r, spec);
  r.diagnostics().ThrowIfAny();
  (void)RunCount(spec);  // throws beyond the limit
  return spec;
}

}  // namespace

SweepSpec ReadSweepFile(const std::string& path) {
  YamlReader r = YamlReader::FromFile(path);
  return Read(r, fs::path(path).parent_path());
}

SweepSpec ReadSweepYaml(const std::string& text, const std::string& name,
                        const fs::path& base_dir) {
  YamlReader r = YamlReader::FromString(text, name);
  return Read(r, base_dir);
}

}  // namespace omnisteer::sweep
