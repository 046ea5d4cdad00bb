#pragma once
/// @file
/// The file underneath the time-series writer (csv_writer.h, open and closed loop): a CSV
/// (numbers with 9 significant digits as printf's %.9g, number_text.h; non-finite values
/// spelled `nan`, `inf`, `-inf` as NumPy and pandas read them) written into `path.tmp` and
/// renamed to `path` at Close(), so a reader never sees a half file under the final name.
/// What was written before a run stopped is kept.
///
/// The cells are collected as numbers, a block of rows at a time; a full block is turned into
/// text and written either by the caller (Formatting::kInline) or by a thread of the file's
/// own (Formatting::kBackground), which then overlaps with the simulation producing the next
/// rows. Both give the same bytes; the background thread is used by default where the machine
/// has more than one hardware thread (Formatting::kAuto).

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace omnisteer::io {

class CsvFile {
 public:
  /// Who turns the rows into text and writes them.
  enum class Formatting {
    kInline,      ///< the caller, whenever a block of rows is full
    kBackground,  ///< a thread of the file's own
    kAuto,        ///< kBackground with more than one hardware thread, else kInline
  };

  /// `path` is the final name; the temporary is path + ".tmp".
  explicit CsvFile(std::filesystem::path path, Formatting formatting = Formatting::kAuto);
  /// Closes (flush, rename) an open file; errors are swallowed (the .tmp stays).
  ~CsvFile();
  CsvFile(const CsvFile&) = delete;
  CsvFile& operator=(const CsvFile&) = delete;

  /// Creates the temporary and writes the header row; throws std::runtime_error naming it.
  void Open(const std::vector<std::string>& columns);
  [[nodiscard]] bool is_open() const { return writer_ != nullptr; }
  /// One cell of the current row.
  void Put(double value) {
    if (next_ == end_) Grow();
    *next_++ = value;
  }
  /// Ends the row; a full block of rows goes to the text. Throws std::runtime_error when
  /// writing failed (in the background: an earlier block's failure).
  void EndRow();
  /// Writes what is left, closes and renames to the final name; a no-op when not open. Throws
  /// std::runtime_error on failure (also one of the background thread).
  void Close();

  [[nodiscard]] long long rows() const { return rows_; }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  /// Whether the rows are written by a background thread (known once open).
  [[nodiscard]] bool background() const;

  /// Rows of numbers: the cells in order, and the number of cells of each row.
  struct Block {
    std::unique_ptr<double[]> cells;
    std::size_t capacity = 0;  ///< cells there is room for
    std::size_t size = 0;      ///< cells used
    std::vector<std::uint32_t> row_sizes;
  };
  class Writer;  // the text and the file (csv_file.cc)

 private:
  void Submit();
  void Grow();

  std::filesystem::path path_;
  std::filesystem::path tmp_path_;
  Formatting formatting_;
  std::unique_ptr<Writer> writer_;
  std::size_t block_cells_ = 0;  // a block is handed on once it holds this many cells
  std::size_t room_ = 0;         // cells a fresh block has room for (block_cells_ + one row)
  Block block_;                  // being filled (its size is set when it is handed on)
  double* row_start_ = nullptr;  // where the current row starts in block_.cells
  double* next_ = nullptr;       // where the next cell goes
  double* end_ = nullptr;        // the end of block_.cells
  long long rows_ = 0;
};

}  // namespace omnisteer::io
