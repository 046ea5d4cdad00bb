#pragma once
/// @file
/// A generic reader for ADAMS/TNO tyre property files (`.tir`).
///
/// The format: `[SECTION]` headers, `KEY = value` lines, comments that start
/// with `$` anywhere outside a quoted string, whole-line comments that start
/// with `!`, values that are numbers or quoted strings (`'PAC2002'`), and
/// free-form table rows (e.g. the `[SHAPE]` table, `{radial width}` and number
/// pairs; the quoted rows of a `{comment_string}` table; `(SUB_BLOCK)` headers, kept as
/// rows). Keys and sections are matched in any case. Every entry remembers its
/// line so that later checks can point at it.
///
/// Reading never throws on bad content: problems (a malformed line, a
/// duplicate key) are collected in `problems()` and reported together with the
/// problems found by whoever interprets the values (see magic_formula_params.h).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "omnisteer/core/diagnostics.h"

namespace omnisteer::plant {

/// One `KEY = value` line of a property file.
struct TirEntry {
  std::string key;      ///< as written in the file
  std::string value;    ///< trimmed text without quotes and without the trailing comment
  bool quoted = false;  ///< true when the value was a quoted string
  int line = 0;         ///< 1-based line in the file
};

/// One `[SECTION]` with its entries and free-form table rows.
struct TirSection {
  std::string name;                     ///< as written, without brackets
  int line = 0;                         ///< 1-based line of the header
  std::vector<TirEntry> entries;        ///< in file order
  std::vector<std::string> table_rows;  ///< lines without `=` (e.g. the [SHAPE] table)
};

/// A parsed property file.
class TirFile {
 public:
  /// Reads and parses `path`; throws `InputError` naming the file when it cannot be opened.
  static TirFile FromFile(const std::string& path);
  /// Parses text; `name` is used as the file name in messages.
  static TirFile FromString(std::string_view text, std::string name);

  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] const std::vector<TirSection>& sections() const { return sections_; }
  /// Problems found while parsing (malformed lines, duplicate keys or sections).
  [[nodiscard]] const std::vector<Problem>& problems() const { return problems_; }

  /// The section named `name` (any case), or nullptr.
  [[nodiscard]] const TirSection* FindSection(std::string_view name) const;
  /// The entry `key` (any case) in section `section` (any case), or nullptr.
  [[nodiscard]] const TirEntry* Find(std::string_view section, std::string_view key) const;

  /// Parses a number the way property files write them (`1.75e+005`, `+3`, `-.5`,
  /// Fortran `1.0D-3`); nullopt when the whole text is not one finite number.
  [[nodiscard]] static std::optional<double> ParseNumber(std::string_view text);

 private:
  std::string file_;
  std::vector<TirSection> sections_;
  std::vector<Problem> problems_;
};

/// True when `a` and `b` are equal ignoring ASCII case.
[[nodiscard]] bool EqualsIgnoreCase(std::string_view a, std::string_view b);

}  // namespace omnisteer::plant
