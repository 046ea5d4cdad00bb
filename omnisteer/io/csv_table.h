#pragma once
/// @file
/// The readers of the project's CSV tables: ParseCsvTable for the tables of numbers
/// (timeseries.csv, reference.csv, speed_profile.csv: a header of `name[unit]` cells, then rows
/// of numbers) and ParseCsvRows for text cells (results.csv, RFC 4180). Every defect is an
/// InputError naming the file, the 1-based line and column, what was found and what was
/// expected.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace omnisteer::io {

/// One column: `fz_fl[N]` is name `fz_fl`, unit `N`.
struct CsvChannel {
  std::string name;
  std::string unit;  ///< empty when the header gives none
  std::vector<double> values;
};

/// A table of columns of equal length.
struct CsvTable {
  std::vector<CsvChannel> channels;
  std::size_t rows = 0;

  /// The column called `name`, or null.
  [[nodiscard]] const CsvChannel* Find(std::string_view name) const;
};

/// A column of words from a fixed list in a table of numbers: each cell is stored as the index
/// of its word in `words`.
struct CsvWordColumn {
  std::string_view name;
  const std::vector<std::string>* words = nullptr;
};

/// How ParseCsvTable reads a table.
struct CsvTableOptions {
  /// the first column must be the time `t`, strictly increasing
  bool time_first = false;
  /// the rows from the first one holding a non-finite number on are dropped (and `*cut_row` set
  /// to its 1-based line) instead of being an error
  bool cut_at_non_finite = false;
  /// this column holds words of its list (null: none)
  const CsvWordColumn* word_column = nullptr;
};

/// Parses CSV `text` (named `file` in messages); throws InputError on the first defect: an
/// empty file, a malformed or repeated header cell, a row of the wrong length, a cell that is
/// not a number (or not a finite one), an empty line inside the data, no data rows.
[[nodiscard]] CsvTable ParseCsvTable(std::string_view text, const std::string& file,
                                     const CsvTableOptions& options,
                                     std::size_t* cut_row = nullptr);

/// Splits CSV text into rows of text cells (RFC 4180: quoted cells may hold commas, doubled
/// quotes and line breaks); a blank line is skipped. `file` names the text in messages (an
/// unterminated quote, text after a closing quote). `lines`, when given, receives each row's
/// 1-based line.
[[nodiscard]] std::vector<std::vector<std::string>> ParseCsvRows(
    std::string_view text, const std::string& file, std::vector<int>* lines = nullptr);

}  // namespace omnisteer::io
