#pragma once
/// @file
/// Reading YAML input with every problem collected (docs/conventions.md, "Errors
/// and exit codes").
///
/// A `YamlReader` wraps one parsed file. Its getters never throw on bad
/// content: they record a `Problem` (file, line, column, key path, what was found
/// and what was expected) in the reader's `Diagnostics` and return
/// `std::nullopt`, so a reader function can go on and report every problem of
/// the file at once, then call `diagnostics().ThrowIfAny()`.
///
/// Example:
/// @code
///   YamlReader r = YamlReader::FromFile("route.yaml");   // throws InputError if unreadable
///   r.CheckKeys(r.root(), "", {"waypoints", "time_step"});
///   auto dt = r.Number(r.root(), "time_step", "", {.min_exclusive = 0.0}).value_or(0.005);
/// @endcode

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "omnisteer/core/diagnostics.h"

namespace omnisteer {

/// Bounds a number must respect; unset members are not checked.
struct NumberRule {
  std::optional<double> min_inclusive = std::nullopt;
  std::optional<double> min_exclusive = std::nullopt;
  std::optional<double> max_inclusive = std::nullopt;
  std::optional<double> max_exclusive = std::nullopt;
};

/// A position coordinate in the plane [m]: within ±10 000 km.
inline constexpr NumberRule kCoordinate{.min_inclusive = -1e7, .max_inclusive = 1e7};

/// Why `text` cannot be YAML for this reader, or nullopt when it is UTF-8 text (a UTF-8
/// byte-order mark is allowed). Checked before parsing, so a binary file or a file in another
/// encoding gets one clear problem instead of a parser message with raw bytes in it:
///   - a UTF-16 or UTF-32 byte-order mark, or the NUL pattern of UTF-16/UTF-32 text without one
///     (every 2nd / 4th..., byte NUL): "is UTF-16 text (little-endian), expected UTF-8 YAML";
///   - any other NUL byte or a control byte other than tab, line feed and carriage return:
///     "is a binary file (a NUL byte at offset N), expected UTF-8 YAML";
///   - a byte sequence that is not UTF-8 (e.g. Latin-1 text): the problem gives its line and
///     column and the byte in hex.
/// `name` is the file name of the problem.
[[nodiscard]] std::optional<Problem> CheckUtf8Text(std::string_view text, const std::string& name);

/// The problem text of an unknown key `key` of a map whose keys are `allowed` (in order):
/// "unknown key; did you mean 'mass'? expected one of: mass, cog_height, …", the hint naming the
/// allowed key nearest by edit distance when it is near enough to be a typo of it (at most
/// max(2, a third of the key's length) edits), left out otherwise.
[[nodiscard]] std::string UnknownKeyMessage(std::string_view key,
                                            const std::vector<std::string_view>& allowed);

class YamlReader {
 public:
  /// Parses `path`; throws `InputError` naming the file (and line) when it cannot be
  /// opened, is not UTF-8 text (`CheckUtf8Text`) or is not valid YAML.
  static YamlReader FromFile(const std::string& path);
  /// Parses YAML text (checked by `CheckUtf8Text` first); `name` is used as the file name in
  /// messages.
  static YamlReader FromString(const std::string& text, const std::string& name);

  [[nodiscard]] const YAML::Node& root() const { return root_; }
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] Diagnostics& diagnostics() { return diagnostics_; }
  [[nodiscard]] const Diagnostics& diagnostics() const { return diagnostics_; }
  /// What the file's reading accepted but a user should hear of (an unknown key of a tyre
  /// file it names): not errors, the commands print them as warnings.
  [[nodiscard]] Diagnostics& warnings() { return warnings_; }
  [[nodiscard]] const Diagnostics& warnings() const { return warnings_; }

  /// Key path of a child: `Join("a.b", "c")` = `a.b.c`, `Join("", "c")` = `c`.
  [[nodiscard]] static std::string Join(std::string_view path, std::string_view key);
  /// Key path of a sequence element: `Index("waypoints", 2)` = `waypoints[2]`.
  [[nodiscard]] static std::string Index(std::string_view path, std::size_t i);

  /// Records a problem located at `node` (its line and column when known).
  void Report(const YAML::Node& node, std::string key_path, std::string message);
  /// Records a warning located at `node` (warnings()).
  void Warn(const YAML::Node& node, std::string key_path, std::string message);

  /// Requires `node` to be a map; records a problem (and returns false) otherwise.
  bool ExpectMap(const YAML::Node& node, const std::string& path);
  /// Requires `node` to be a sequence.
  bool ExpectSequence(const YAML::Node& node, const std::string& path);
  /// Records every key of map `node` that is not in `allowed`, with the allowed keys listed.
  void CheckKeys(const YAML::Node& node, const std::string& path,
                 std::initializer_list<std::string_view> allowed);
  /// As above; the keys of `also_accepted` (older spellings) are known too but not listed.
  void CheckKeys(const YAML::Node& node, const std::string& path,
                 const std::vector<std::string_view>& allowed,
                 const std::vector<std::string_view>& also_accepted = {});

  /// True when `node` is a map holding `key`.
  [[nodiscard]] static bool Has(const YAML::Node& node, std::string_view key);

  /// A finite number at `node[key]` within `rule`. Missing: problem "required key is missing"
  /// when `required`, else nullopt silently.
  std::optional<double> Number(const YAML::Node& node, std::string_view key,
                               const std::string& path, NumberRule rule = {},
                               bool required = false);
  /// A finite number that must be present.
  std::optional<double> RequiredNumber(const YAML::Node& node, std::string_view key,
                                       const std::string& path, NumberRule rule = {}) {
    return Number(node, key, path, rule, true);
  }
  /// A number given as the node itself (e.g. a sequence element).
  std::optional<double> NumberValue(const YAML::Node& value, const std::string& path,
                                    NumberRule rule = {});
  /// A string at `node[key]`, optionally one of `choices` (empty: any).
  std::optional<std::string> String(const YAML::Node& node, std::string_view key,
                                    const std::string& path,
                                    std::initializer_list<std::string_view> choices = {},
                                    bool required = false);
  /// As above with the choices in a vector.
  std::optional<std::string> String(const YAML::Node& node, std::string_view key,
                                    const std::string& path,
                                    const std::vector<std::string_view>& choices,
                                    bool required = false);
  /// An integer at `node[key]` within [min, max].
  std::optional<long long> Integer(const YAML::Node& node, std::string_view key,
                                   const std::string& path, long long min, long long max,
                                   bool required = false);
  /// A boolean (true/false) at `node[key]`.
  std::optional<bool> Bool(const YAML::Node& node, std::string_view key, const std::string& path,
                           bool required = false);

 private:
  YamlReader(YAML::Node root, std::string file) : root_(std::move(root)), file_(std::move(file)) {}
  [[nodiscard]] Problem At(const YAML::Node& node, std::string key_path, std::string message) const;
  YAML::Node root_;
  std::string file_;
  Diagnostics diagnostics_;
  Diagnostics warnings_;
};

}  // namespace omnisteer
