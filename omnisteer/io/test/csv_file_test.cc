#include "omnisteer/io/csv_file.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <charconv>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "omnisteer/core/test/file_text.h"
#include "omnisteer/core/test/temp_dir.h"

namespace omnisteer::io {
namespace {

using test_support::ReadText;

namespace fs = std::filesystem;
using Formatting = CsvFile::Formatting;

/// The text of one cell as the standard library writes it (9 significant digits, %.9g).
std::string Cell(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  return std::string(buf,
                     std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 9).ptr);
}

/// Rows of all kinds: values over many decades and both signs, zeros, non-finite values, one
/// row far longer than a block and one with no cells.
std::vector<std::vector<double>> SomeRows() {
  std::vector<std::vector<double>> rows;
  unsigned state = 12345;
  const auto next = [&state] {
    state = state * 1103515245U + 12345U;
    return static_cast<double>((state >> 8) & 0xffff) / 65536.0;
  };
  for (int r = 0; r < 3000; ++r) {
    std::vector<double> row;
    for (int c = 0; c < 7; ++c) {
      const double magnitude = std::pow(10.0, std::floor(next() * 40.0) - 20.0);
      row.push_back((next() < 0.5 ? -1.0 : 1.0) * next() * magnitude);
    }
    rows.push_back(row);
  }
  rows[10] = {0.0,
              -0.0,
              std::numeric_limits<double>::quiet_NaN(),
              std::numeric_limits<double>::infinity(),
              -std::numeric_limits<double>::infinity(),
              1.0,
              123456789.5};
  rows[1500] = std::vector<double>(20000, 0.125);  // longer than any block
  rows[2000] = {};
  return rows;
}

std::string Expected(const std::vector<std::vector<double>>& rows) {
  std::string text = "a,b,c,d,e,f,g\n";
  for (const std::vector<double>& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) text += (i > 0 ? "," : "") + Cell(row[i]);
    text += '\n';
  }
  return text;
}

void Write(const fs::path& path, Formatting formatting,
           const std::vector<std::vector<double>>& rows) {
  CsvFile file(path, formatting);
  file.Open({"a", "b", "c", "d", "e", "f", "g"});
  EXPECT_EQ(file.background(), formatting == Formatting::kBackground);
  for (const std::vector<double>& row : rows) {
    for (const double v : row) file.Put(v);
    file.EndRow();
  }
  EXPECT_EQ(file.rows(), static_cast<long long>(rows.size()));
  // nothing under the final name before Close
  EXPECT_FALSE(fs::exists(path));
  file.Close();
}

TEST(CsvFileTest, InlineAndBackgroundWriteTheStandardLibrarysText) {
  const fs::path dir = test_support::FreshTempDir("csv_file_text");
  const std::vector<std::vector<double>> rows = SomeRows();
  const std::string expected = Expected(rows);
  for (const Formatting f : {Formatting::kInline, Formatting::kBackground}) {
    const fs::path path = dir / (f == Formatting::kInline ? "inline.csv" : "background.csv");
    Write(path, f, rows);
    EXPECT_EQ(ReadText(path), expected);
    EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
  }
}

TEST(CsvFileTest, ARowNotEndedIsLeftOut) {
  const fs::path path = test_support::FreshTempDir("csv_file_unended") / "t.csv";
  CsvFile file(path, Formatting::kBackground);
  file.Open({"x", "y"});
  file.Put(1.0);
  file.Put(2.0);
  file.EndRow();
  file.Put(3.0);
  file.Close();
  EXPECT_EQ(ReadText(path), "x,y\n1,2\n");
}

// A write that fails (the file size limit of the process) is reported by Close in both
// modes, and the final name never appears.
TEST(CsvFileTest, AFailedWriteIsReportedAndNoFileAppears) {
  const fs::path dir = test_support::FreshTempDir("csv_file_failure");
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);  // write() fails with EFBIG instead
  rlimit old_limit{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  rlimit limit = old_limit;
  limit.rlim_cur = 100 * 1024;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &limit), 0);
  for (const Formatting f : {Formatting::kInline, Formatting::kBackground}) {
    const fs::path path = dir / (f == Formatting::kInline ? "inline.csv" : "background.csv");
    bool threw = false;
    try {
      CsvFile file(path, f);
      file.Open({"v"});
      for (int i = 0; i < 100000; ++i) {
        file.Put(1.0 / (i + 3.0));
        file.EndRow();
      }
      file.Close();
    } catch (const std::runtime_error& e) {
      threw = true;
      EXPECT_NE(std::string(e.what()).find("cannot write " + path.string() + ".tmp"),
                std::string::npos)
          << e.what();
    }
    EXPECT_TRUE(threw);
    EXPECT_FALSE(fs::exists(path));
  }
  setrlimit(RLIMIT_FSIZE, &old_limit);
  std::signal(SIGXFSZ, old_handler);
}

}  // namespace
}  // namespace omnisteer::io
