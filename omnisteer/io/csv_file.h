#pragma once
/// @file
/// The file underneath both time-series writers (csv_writer.h, closed_loop_output.h): a CSV
/// written through a 64 KiB buffer (numbers with 9 significant digits as printf's %.9g,
/// number_text.h; non-finite values spelled `nan`, `inf`, `-inf` as NumPy and pandas read
/// them) into `path.tmp`, renamed to `path` at Close(), so a reader never sees a half file
/// under the final name. What was written before a run stopped is kept.

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace omnisteer::io {

class CsvFile {
 public:
  /// `path` is the final name; the temporary is path + ".tmp".
  explicit CsvFile(std::filesystem::path path);
  /// Closes (flush, rename) an open file; errors are swallowed (the .tmp stays).
  ~CsvFile();
  CsvFile(const CsvFile&) = delete;
  CsvFile& operator=(const CsvFile&) = delete;

  /// Creates the temporary and writes the header row; throws std::runtime_error naming it.
  void Open(const std::vector<std::string>& columns);
  [[nodiscard]] bool is_open() const { return file_ != nullptr; }
  /// One cell of the current row.
  void Put(double value);
  /// Ends the row (the buffer holds at least one whole row; it is written when full).
  void EndRow();
  /// Flushes, closes and renames to the final name; a no-op when not open. Throws on failure.
  void Close();

  [[nodiscard]] long long rows() const { return rows_; }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  void Flush();

  std::filesystem::path path_;
  std::filesystem::path tmp_path_;
  std::FILE* file_ = nullptr;
  std::string buffer_;
  std::size_t used_ = 0;
  long long rows_ = 0;
};

}  // namespace omnisteer::io
