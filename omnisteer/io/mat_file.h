#pragma once
/// @file
/// MATLAB files of a run: `timeseries.mat` beside timeseries.csv (`omnisteer run --mat`, or the
/// scenario key `output: {mat: true}`), written with libmatio.
///
/// Contents:
/// - one variable per channel, a column vector named as the CSV column without its unit suffix
///   (`x[m]` → `x`, `steer_torque_fl[Nm]` → `steer_torque_fl`), holding exactly the CSV's values
///   (the table is read back from the CSV just written, so both files agree to the bit);
/// - `units`: a struct with one char field per channel (`units.x` = 'm'; '' when the header has
///   no unit);
/// - `summary`: summary.json as a struct: numbers are doubles, booleans logicals, strings char
///   rows, null an empty double [], objects structs, arrays of numbers double row vectors and
///   other arrays cell rows. A key that is not a MATLAB name (`reference.csv`) has each other
///   character replaced by '_' (`reference_csv`), a leading 'x' when it does not start with a
///   letter, and is cut to 63 characters.
///
/// Format: MATLAB 5 level 5 MAT-file with zlib compression (MATLAB 7's default `-v7`), which
/// MATLAB since R14, Octave and scipy.io.loadmat read without HDF5. The HDF5-based v7.3 is only
/// needed for a variable beyond 2 GB; a run's channel holds 8 bytes per output step (a million
/// steps are 8 MB).
///
/// A sweep's `results.mat` (`omnisteer sweep --mat`) holds results.csv the same way: a double
/// column per numeric column, a cell column of char rows per text column (status, reason, …).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "omnisteer/io/csv_table.h"

namespace omnisteer::io {

/// `name` as a MATLAB variable or field name (see the file comment).
[[nodiscard]] std::string MatlabName(const std::string& name);

/// Writes `path` (via `path`.tmp renamed into place) with one variable per column of `table`,
/// `units` and, when `summary` is not null, `summary`. Throws OutputError when the file cannot
/// be written, InputError when two columns have the same MATLAB name.
void WriteMatFile(const CsvTable& table, const nlohmann::json& summary,
                  const std::filesystem::path& path);

/// Writes `path` with one variable per column of a text table (`names`, then `rows` of cells,
/// as a sweep's results.csv): a column whose every non-empty cell is a finite number is a double
/// column vector (an empty cell NaN), any other a cell column of char rows. Throws as
/// WriteMatFile.
void WriteMatTable(const std::vector<std::string>& names,
                   const std::vector<std::vector<std::string>>& rows,
                   const std::filesystem::path& path);

/// Reads `csv` (a timeseries.csv just written) and writes `mat` from it and `summary`.
void WriteTimeSeriesMat(const std::filesystem::path& csv, const nlohmann::json& summary,
                        const std::filesystem::path& mat);

}  // namespace omnisteer::io
