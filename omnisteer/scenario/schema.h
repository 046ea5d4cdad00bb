#pragma once
/// @file
/// One declarative schema per section of a scenario file: every key written once.
///
/// A `SectionSchema<Spec>` lists the keys of one map of the file, in reading order. Each key
/// names the field of `Spec` it fills (an accessor), its key, its unit, its range, older
/// spellings still read (aliases) and one line of doc; nested maps are keys holding a schema of
/// their own (on the same `Spec`). The schema drives
///   - the reading of the section (`Read`): the unknown-key problems with the nearest known key
///     (`UnknownKeyMessage`), every value's type and range problem at its line, all at once;
///   - the key reference (`Reference`, docs/scenario_keys.md, `omnisteer keys --markdown`), whose
///     defaults come from the spec the caller passes (a default-constructed one), so that they
///     cannot drift from the code;
///   - the spelling of a key path in a file (`AsSpelledIn`), for the key paths a sweep varies.
///
/// Example:
/// @code
///   SectionSchema<SensorParams> s("sensors", "measurement noise");
///   s.Integer("delay_periods", Field(delay_periods), -1000, 1000, "delay in controller periods");
///   s.Read(reader, root["sensors"], "sensors", &params);
/// @endcode
///
/// A key given under two spellings (a name and its alias) is a problem at the second.

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "omnisteer/scenario/yaml_reader.h"

namespace omnisteer {

/// One row of the key reference (docs/scenario_keys.md).
struct KeyReference {
  std::string path;           ///< key path, e.g. `controller.steering.p`
  std::string type;           ///< number, integer, true/false, one of a | b, list, map
  std::string unit;           ///< the unit of the value in the file; "-" dimensionless, "" none
  std::string range;          ///< the values accepted, e.g. "> 0", "[0, 1]"; "" any
  std::string default_value;  ///< the default, in the file's unit; "" none (e.g. a map)
  std::string aliases;        ///< older spellings of the key, read the same
  std::string doc;            ///< one line
};

/// The text of `rule` for the reference: "> 0", ">= 0", "[0, 1]", "(0, 1]", "" when unbounded.
[[nodiscard]] std::string DescribeRule(const NumberRule& rule);
/// A number for the reference: six significant digits; NaN (a value the run fills in) is
/// "unset", ∞ is "off" when `off_allowed`, else "inf".
[[nodiscard]] std::string FormatReferenceNumber(double value, bool off_allowed = false);
/// The markdown table of `rows` (key path, type, unit, range, default, doc; aliases in the doc).
[[nodiscard]] std::string KeyReferenceMarkdown(const std::vector<KeyReference>& rows);
/// The spelling of `name` or one of `aliases` that map `node` holds, nullopt when none. When
/// more than one is given, the later ones are a problem "given twice" at their line.
[[nodiscard]] std::optional<std::string> FindKeySpelling(YamlReader& r, const YAML::Node& node,
                                                         const std::string& path,
                                                         const std::string& name,
                                                         const std::vector<std::string>& aliases);

/// Builds the accessor of member `expr` of a `Spec& s` for a schema, e.g.
/// `OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.speed.p_v)`.
#define OMNISTEER_SCHEMA_FIELD(Spec, expr) \
  [](Spec & field_owner) -> auto& { return field_owner.expr; }

/// The keys of one map of a scenario file, filling a `Spec` (see the file comment).
template <class Spec>
class SectionSchema {
 public:
  /// Reads the value `map[key]` (present; `key` the spelling used), `path` the key path of the
  /// map; problems go to the reader.
  using ReadFn = std::function<void(YamlReader&, const YAML::Node& map, const std::string& key,
                                    const std::string& path, Spec&)>;
  /// The value of the key in `spec`, as the reference shows it.
  using ShowFn = std::function<std::string(const Spec&)>;
  /// Something done after the map was read (e.g. a value copied to where a second block needs it).
  using AfterFn = std::function<void(Spec&)>;

  /// `name` is the key of the map in its parent ("" for the file's top level), `doc` one line.
  SectionSchema(std::string name, std::string doc) : name_(std::move(name)), doc_(std::move(doc)) {}

  /// A number in the file's `unit`, stored as `value · scale` (e.g. π/180 for a key in degrees);
  /// `rule` is checked on the file's value. The default shown is the stored value / scale.
  SectionSchema& Number(std::string name, std::string unit, double& (*field)(Spec&),
                        NumberRule rule, std::string doc, double scale = 1.0) {
    Key k = MakeKey(std::move(name), "number", std::move(unit), DescribeRule(rule), std::move(doc));
    k.read = [field, rule, scale](YamlReader& r, const YAML::Node& map, const std::string& key,
                                  const std::string& path, Spec& s) {
      if (auto v = r.Number(map, key, path, rule)) field(s) = *v * scale;
    };
    k.show = [field, scale](const Spec& s) {
      return FormatReferenceNumber(field(const_cast<Spec&>(s)) / scale);
    };
    keys_.push_back(std::move(k));
    return *this;
  }

  /// A number in the file's `unit` stored as `to_si(value)` and shown as `from_si(stored)` (e.g.
  /// KmhToMps and MpsToKmh), `rule` checked on the file's value.
  SectionSchema& Number(std::string name, std::string unit, double& (*field)(Spec&),
                        NumberRule rule, std::string doc, double (*to_si)(double),
                        double (*from_si)(double)) {
    Key k = MakeKey(std::move(name), "number", std::move(unit), DescribeRule(rule), std::move(doc));
    k.read = [field, rule, to_si](YamlReader& r, const YAML::Node& map, const std::string& key,
                                  const std::string& path, Spec& s) {
      if (auto v = r.Number(map, key, path, rule)) field(s) = to_si(*v);
    };
    k.show = [field, from_si](const Spec& s) {
      return FormatReferenceNumber(from_si(field(const_cast<Spec&>(s))));
    };
    keys_.push_back(std::move(k));
    return *this;
  }

  /// A number as `Number`, or the word `off` for ∞ (no limit).
  SectionSchema& NumberOrOff(std::string name, std::string unit, double& (*field)(Spec&),
                             NumberRule rule, std::string doc) {
    std::string range = DescribeRule(rule);
    range = range.empty() ? "a number or off" : range + ", or off";
    Key k = MakeKey(std::move(name), "number or off", std::move(unit), std::move(range),
                    std::move(doc));
    k.read = [field, rule](YamlReader& r, const YAML::Node& map, const std::string& key,
                           const std::string& path, Spec& s) {
      const YAML::Node value = map[key];
      if (value.IsScalar() && value.Scalar() == "off") {
        field(s) = std::numeric_limits<double>::infinity();
      } else if (auto v = r.Number(map, key, path, rule)) {
        field(s) = *v;
      }
    };
    k.show = [field](const Spec& s) {
      return FormatReferenceNumber(field(const_cast<Spec&>(s)), true);
    };
    keys_.push_back(std::move(k));
    return *this;
  }

  /// An integer in [min, max] stored in an integer field (`int`, `std::uint64_t`...).
  template <class F>
  SectionSchema& Integer(std::string name, F field, long long min, long long max, std::string doc) {
    using T = std::remove_reference_t<decltype(field(std::declval<Spec&>()))>;
    Key k = MakeKey(std::move(name), "integer", "", IntegerRange(min, max), std::move(doc));
    k.read = [field, min, max](YamlReader& r, const YAML::Node& map, const std::string& key,
                               const std::string& path, Spec& s) {
      if (auto v = r.Integer(map, key, path, min, max)) field(s) = static_cast<T>(*v);
    };
    k.show = [field](const Spec& s) { return std::to_string(field(const_cast<Spec&>(s))); };
    keys_.push_back(std::move(k));
    return *this;
  }

  /// true or false.
  SectionSchema& Bool(std::string name, bool& (*field)(Spec&), std::string doc) {
    Key k = MakeKey(std::move(name), "true/false", "", "", std::move(doc));
    k.read = [field](YamlReader& r, const YAML::Node& map, const std::string& key,
                     const std::string& path, Spec& s) {
      if (auto v = r.Bool(map, key, path)) field(s) = *v;
    };
    k.show = [field](const Spec& s) { return field(const_cast<Spec&>(s)) ? "true" : "false"; };
    keys_.push_back(std::move(k));
    return *this;
  }

  /// One of the words of `choices`, each standing for a value of the enumeration `E`.
  template <class F>
  SectionSchema& Choice(
      std::string name, F field,
      std::vector<std::pair<
          std::string, std::remove_reference_t<decltype(std::declval<F>()(std::declval<Spec&>()))>>>
          choices,
      std::string doc) {
    std::string type = "one of ";
    for (std::size_t i = 0; i < choices.size(); ++i) {
      type += (i == 0 ? "" : " \\| ") + choices[i].first;
    }
    Key k = MakeKey(std::move(name), std::move(type), "", "", std::move(doc));
    k.read = [field, choices](YamlReader& r, const YAML::Node& map, const std::string& key,
                              const std::string& path, Spec& s) {
      std::vector<std::string_view> words;
      for (const auto& c : choices) words.emplace_back(c.first);
      if (auto v = r.String(map, key, path, words)) {
        for (const auto& c : choices) {
          if (c.first == *v) field(s) = c.second;
        }
      }
    };
    k.show = [field, choices](const Spec& s) {
      for (const auto& c : choices) {
        if (c.second == field(const_cast<Spec&>(s))) return c.first;
      }
      return std::string();
    };
    keys_.push_back(std::move(k));
    return *this;
  }

  /// A key read by `read` and shown by `show` (a table, a list of fixed length...).
  SectionSchema& Custom(std::string name, std::string type, std::string unit, std::string range,
                        ReadFn read, ShowFn show, std::string doc) {
    Key k = MakeKey(std::move(name), std::move(type), std::move(unit), std::move(range),
                    std::move(doc));
    k.read = std::move(read);
    k.show = std::move(show);
    keys_.push_back(std::move(k));
    return *this;
  }

  /// A nested map, read by `section` (whose name is the key).
  SectionSchema& Section(SectionSchema section) {
    Key k = MakeKey(section.name_, "map", "", "", section.doc_);
    k.section = std::make_shared<const SectionSchema>(std::move(section));
    std::shared_ptr<const SectionSchema> inner = k.section;
    k.read = [inner](YamlReader& r, const YAML::Node& map, const std::string& key,
                     const std::string& path,
                     Spec& s) { inner->Read(r, map[key], YamlReader::Join(path, key), &s); };
    keys_.push_back(std::move(k));
    return *this;
  }

  /// An older spelling of the key declared last, read the same.
  SectionSchema& Alias(std::string old_name) {
    keys_.back().aliases.push_back(std::move(old_name));
    return *this;
  }

  /// The range of the key declared last as the reference shows it, where the blocks' own
  /// Validate checks it against other keys (e.g. "(90, the steering stop)").
  SectionSchema& Range(std::string text) {
    keys_.back().range = std::move(text);
    return *this;
  }

  /// The default of the key declared last as the reference shows it when the spec leaves the
  /// value unset (NaN: "filled in by the run from ..."), e.g. "80 % of the motors' force / mass".
  SectionSchema& WhenUnset(std::string text) {
    Key& k = keys_.back();
    k.show = [show = std::move(k.show), text = std::move(text)](const Spec& spec) {
      const std::string shown = show(spec);
      return shown == "unset" ? text : shown;
    };
    return *this;
  }

  /// Run after this map was read (when it is present and a map).
  SectionSchema& After(AfterFn after) {
    after_ = std::move(after);
    return *this;
  }

  /// Reads map `node` at key path `path` into `spec`: the keys' problems go to the reader.
  void Read(YamlReader& r, const YAML::Node& node, const std::string& path, Spec* spec) const {
    if (!r.ExpectMap(node, path)) return;
    std::vector<std::string_view> allowed;
    std::vector<std::string_view> also;
    for (const Key& k : keys_) {
      allowed.emplace_back(k.name);
      for (const std::string& a : k.aliases) also.emplace_back(a);
    }
    r.CheckKeys(node, path, allowed, also);
    for (const Key& k : keys_) {
      if (std::optional<std::string> key = FindKeySpelling(r, node, path, k.name, k.aliases)) {
        k.read(r, node, *key, path, *spec);
      }
    }
    if (after_) after_(*spec);
  }

  /// The rows of the key reference of this map at key path `path`, with the defaults of
  /// `defaults` (nested maps after their key).
  void Reference(const std::string& path, const Spec& defaults,
                 std::vector<KeyReference>* rows) const {
    for (const Key& k : keys_) {
      KeyReference row{YamlReader::Join(path, k.name),
                       k.type,
                       k.unit,
                       k.range,
                       k.show ? k.show(defaults) : std::string(),
                       "",
                       k.doc};
      for (const std::string& a : k.aliases) row.aliases += (row.aliases.empty() ? "" : ", ") + a;
      rows->push_back(std::move(row));
      if (k.section) k.section->Reference(YamlReader::Join(path, k.name), defaults, rows);
    }
  }

  /// Key path `path` (relative to map `node`, list indices allowed) with each key of the schema
  /// spelled as `node` spells it: the older name where the file uses it, else the name. Keys
  /// the schema does not know are kept as they are. So a sweep or `--set` that names a key by
  /// either spelling sets the one the file holds, and a block's problem names the file's key.
  [[nodiscard]] std::string AsSpelledIn(const YAML::Node& node, std::string_view path) const {
    const std::size_t end = path.find_first_of(".[");
    const std::string first(path.substr(0, end));
    const std::string_view rest = end == std::string_view::npos ? "" : path.substr(end);
    for (const Key& k : keys_) {
      bool match = first == k.name;
      for (const std::string& a : k.aliases) match = match || first == a;
      if (!match) continue;
      std::string spelled = k.name;
      for (const std::string& a : k.aliases) {
        if (!YamlReader::Has(node, k.name) && YamlReader::Has(node, a)) spelled = a;
      }
      if (k.section && rest.size() > 1 && rest[0] == '.') {
        const YAML::Node child = YamlReader::Has(node, spelled) ? node[spelled] : YAML::Node();
        return spelled + "." + k.section->AsSpelledIn(child, rest.substr(1));
      }
      return spelled + std::string(rest);
    }
    return std::string(path);
  }

  /// The (name, older name) pairs of this map's own keys.
  [[nodiscard]] std::vector<std::pair<std::string, std::string>> Aliases() const {
    std::vector<std::pair<std::string, std::string>> out;
    for (const Key& k : keys_) {
      for (const std::string& a : k.aliases) out.emplace_back(k.name, a);
    }
    return out;
  }

  [[nodiscard]] const std::string& name() const { return name_; }

 private:
  struct Key {
    std::string name;
    std::vector<std::string> aliases;
    std::string type;
    std::string unit;
    std::string range;
    std::string doc;
    ReadFn read;
    ShowFn show;
    std::shared_ptr<const SectionSchema> section;
  };

  static Key MakeKey(std::string name, std::string type, std::string unit, std::string range,
                     std::string doc) {
    Key k;
    k.name = std::move(name);
    k.type = std::move(type);
    k.unit = std::move(unit);
    k.range = std::move(range);
    k.doc = std::move(doc);
    return k;
  }

  static std::string IntegerRange(long long min, long long max) {
    return "[" + std::to_string(min) + ", " + std::to_string(max) + "]";
  }

  std::string name_;
  std::string doc_;
  std::vector<Key> keys_;
  AfterFn after_;
};

}  // namespace omnisteer
