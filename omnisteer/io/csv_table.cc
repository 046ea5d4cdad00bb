#include "omnisteer/io/csv_table.h"

#include <charconv>
#include <cmath>
#include <system_error>
#include <utility>

#include "omnisteer/core/diagnostics.h"

namespace omnisteer::io {

namespace {

[[noreturn]] void Fail(const std::string& file, int line, int column, std::string message) {
  Problem p;
  p.file = file;
  p.line = line;
  p.column = column;
  p.message = std::move(message);
  throw InputError({p});
}

std::string Shown(std::string_view cell) {
  std::string s(cell.substr(0, 40));
  if (cell.size() > 40) s += "…";
  return "'" + s + "'";
}

// splits `line` at commas into `cells` (views into `line`) with their 1-based columns
void SplitCells(std::string_view line, std::vector<std::string_view>* cells,
                std::vector<int>* columns) {
  cells->clear();
  columns->clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
    cells->push_back(line.substr(start, end - start));
    columns->push_back(static_cast<int>(start) + 1);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
}

// one line after the other, without the line end (\n or \r\n)
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}
  bool Next(std::string_view* line) {
    if (pos_ >= text_.size()) return false;
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    std::string_view l = text_.substr(pos_, end - pos_);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    pos_ = end + 1;
    ++number_;
    *line = l;
    return true;
  }
  [[nodiscard]] int number() const { return number_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int number_ = 0;
};

// a number cell; `finite` false for nan/inf (which from_chars accepts)
bool ParseNumber(std::string_view cell, double* value) {
  while (!cell.empty() && cell.front() == ' ') cell.remove_prefix(1);
  while (!cell.empty() && cell.back() == ' ') cell.remove_suffix(1);
  if (cell.empty()) return false;
  if (cell.front() == '+') cell.remove_prefix(1);
  const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), *value);
  return r.ec == std::errc() && r.ptr == cell.data() + cell.size();
}

std::string Joined(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

}  // namespace

const CsvChannel* CsvTable::Find(std::string_view name) const {
  for (const CsvChannel& c : channels) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

CsvTable ParseCsvTable(std::string_view text, const std::string& file,
                       const CsvTableOptions& options, std::size_t* cut_row) {
  const bool time_first = options.time_first;
  const bool cut_at_non_finite = options.cut_at_non_finite;
  const CsvWordColumn* word_column = options.word_column;
  if (cut_row != nullptr) *cut_row = 0;
  LineReader reader(text);
  std::string_view line;
  if (!reader.Next(&line) || line.empty()) {
    Fail(file, 1, 1, "empty file, expected a header row `t[s],…` and rows of numbers");
  }
  std::vector<std::string_view> cells;
  std::vector<int> columns;
  SplitCells(line, &cells, &columns);
  CsvTable ts;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    std::string_view c = cells[i];
    CsvChannel ch;
    const std::size_t open = c.find('[');
    if (open != std::string_view::npos) {
      if (c.back() != ']') {
        Fail(file, 1, columns[i],
             "header cell " + Shown(c) + ": expected `name[unit]` (a closing ']')");
      }
      ch.name = std::string(c.substr(0, open));
      ch.unit = std::string(c.substr(open + 1, c.size() - open - 2));
    } else {
      ch.name = std::string(c);
    }
    if (ch.name.empty()) Fail(file, 1, columns[i], "header cell " + Shown(c) + ": empty name");
    for (const CsvChannel& other : ts.channels) {
      if (other.name == ch.name) {
        Fail(file, 1, columns[i], "channel '" + ch.name + "' appears twice in the header");
      }
    }
    ts.channels.push_back(std::move(ch));
  }
  if (time_first && ts.channels.front().name != "t") {
    Fail(file, 1, 1, "first header cell is " + Shown(cells.front()) + ", expected the time `t[s]`");
  }
  const std::size_t n = ts.channels.size();
  std::size_t word_index = n;  // none
  if (word_column != nullptr) {
    for (std::size_t i = 0; i < n; ++i) {
      if (ts.channels[i].name == word_column->name) word_index = i;
    }
  }
  const std::size_t estimate = text.size() / (n * 8 + 1) + 1;
  for (CsvChannel& c : ts.channels) c.values.reserve(estimate);

  std::vector<double> row(n);
  double last_t = -INFINITY;
  while (reader.Next(&line)) {
    if (line.empty()) {
      // only trailing empty lines are allowed
      std::string_view rest;
      while (reader.Next(&rest)) {
        if (!rest.empty()) Fail(file, reader.number() - 1, 1, "empty line inside the data");
      }
      break;
    }
    SplitCells(line, &cells, &columns);
    if (cells.size() != n) {
      Fail(file, reader.number(), 1,
           "row has " + std::to_string(cells.size()) + " cells, expected " + std::to_string(n) +
               " (one per header column)");
    }
    bool non_finite = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (i == word_index) {
        const std::vector<std::string>& words = *word_column->words;
        std::size_t w = 0;
        while (w < words.size() && words[w] != cells[i]) ++w;
        if (w == words.size()) {
          Fail(file, reader.number(), columns[i],
               "column '" + ts.channels[i].name + "': " + Shown(cells[i]) + ", expected one of " +
                   Joined(words));
        }
        row[i] = static_cast<double>(w);
        continue;
      }
      if (!ParseNumber(cells[i], &row[i])) {
        Fail(file, reader.number(), columns[i],
             "column '" + ts.channels[i].name + "': " + Shown(cells[i]) +
                 " is not a number, expected a decimal number");
      }
      if (!std::isfinite(row[i])) {
        if (!cut_at_non_finite) {
          Fail(file, reader.number(), columns[i],
               "column '" + ts.channels[i].name + "': " + Shown(cells[i]) +
                   ", expected a finite number");
        }
        non_finite = true;
      }
    }
    if (non_finite) {
      if (cut_row != nullptr) *cut_row = static_cast<std::size_t>(reader.number());
      break;
    }
    if (time_first && !(row[0] > last_t)) {
      Fail(file, reader.number(), 1,
           "time " + std::string(cells[0]) +
               " s does not increase (previous row: " + std::to_string(last_t) + " s)");
    }
    last_t = row[0];
    for (std::size_t i = 0; i < n; ++i) ts.channels[i].values.push_back(row[i]);
    ++ts.rows;
  }
  if (ts.rows == 0) {
    Fail(file, 2, 1, "no data rows after the header, expected at least one row of numbers");
  }
  return ts;
}


std::vector<std::vector<std::string>> ParseCsvRows(std::string_view text, const std::string& file,
                                                   std::vector<int>* lines) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string cell;
  int line = 1;
  int row_line = 1;
  bool quoted = false;
  bool after_quote = false;  // a quoted cell has closed: only `,` or the end of line may follow
  bool any = false;          // the current row has some text
  auto end_row = [&] {
    if (any || !row.empty()) {
      row.push_back(std::move(cell));
      rows.push_back(std::move(row));
      if (lines != nullptr) lines->push_back(row_line);
    }
    row.clear();
    cell.clear();
    any = false;
    after_quote = false;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          cell += '"';
          ++i;
        } else {
          quoted = false;
          after_quote = true;
        }
      } else {
        if (c == '\n') ++line;
        cell += c;
      }
      continue;
    }
    if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') continue;
    if (c == '\n' || c == '\r') {
      end_row();
      ++line;
      row_line = line;
      continue;
    }
    if (c == ',') {
      row.push_back(std::move(cell));
      cell.clear();
      any = true;
      after_quote = false;
      continue;
    }
    if (after_quote) {
      Fail(file, line, 0,
           std::string("text after the closing quote of a cell ('") + c +
               "'), expected ',' or the end of the line");
    }
    if (c == '"' && cell.empty()) {
      quoted = true;
      any = true;
      continue;
    }
    cell += c;
    any = true;
  }
  if (quoted) Fail(file, row_line, 0, "a quoted cell is not closed before the end of the file");
  end_row();
  return rows;
}

}  // namespace omnisteer::io
