#include "omnisteer/plant/tyre/tir_file.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace omnisteer::plant {

namespace {

char ToUpper(char c) { return static_cast<char>(std::toupper(static_cast<unsigned char>(c))); }

std::string_view Trim(std::string_view s) {
  const auto is_space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

// the part of a line before a `$` comment that is not inside quotes
std::string_view StripComment(std::string_view line) {
  char quote = '\0';
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote != '\0') {
      if (c == quote) quote = '\0';
    } else if (c == '\'' || c == '"') {
      quote = c;
    } else if (c == '$') {
      return line.substr(0, i);
    }
  }
  return line;
}

// a row of a free-form table: a `{column names}` header, numbers, a quoted string (the
// `{comment_string}` table of an [MDI_HEADER]) or a `(SUB_BLOCK)` header
bool IsTableRow(std::string_view s) {
  const char c = s.front();
  return c == '{' || c == '+' || c == '-' || c == '.' || c == '\'' || c == '"' ||
         std::isdigit(static_cast<unsigned char>(c)) != 0 || (c == '(' && s.back() == ')');
}

bool IsKeyName(std::string_view s) {
  if (s.empty()) return false;
  for (const char c : s) {
    if (std::isalnum(static_cast<unsigned char>(c)) == 0 && c != '_') return false;
  }
  return true;
}

}  // namespace

bool EqualsIgnoreCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (ToUpper(a[i]) != ToUpper(b[i])) return false;
  }
  return true;
}

std::optional<double> TirFile::ParseNumber(std::string_view text) {
  std::string s(Trim(text));
  if (s.empty()) return std::nullopt;
  // Fortran-style exponent
  for (char& c : s) {
    if (c == 'D' || c == 'd') c = 'e';
  }
  std::string_view v(s);
  if (v.front() == '+') v.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), value);
  if (ec != std::errc() || end != v.data() + v.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

TirFile TirFile::FromFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError({Problem{path, 0, 0, "", "cannot open the tyre property file"}});
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return FromString(buffer.str(), path);
}

TirFile TirFile::FromString(std::string_view text, std::string name) {
  TirFile tir;
  tir.file_ = std::move(name);
  int line_number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t eol = std::min(text.find('\n', pos), text.size());
    std::string_view raw = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_number;
    if (!raw.empty() && raw.back() == '\r') raw.remove_suffix(1);

    // whole-line `!` comments, then trailing `$` comments
    std::string_view line = Trim(raw);
    if (line.empty() || line.front() == '!') continue;
    line = Trim(StripComment(line));
    if (line.empty()) continue;

    const auto report = [&](std::string key_path, std::string message) {
      tir.problems_.push_back(
          Problem{tir.file_, line_number, 0, std::move(key_path), std::move(message)});
    };

    if (line.front() == '[') {
      const std::size_t close = line.find(']');
      const std::string_view section =
          close == std::string_view::npos ? std::string_view{} : Trim(line.substr(1, close - 1));
      if (close == std::string_view::npos || !IsKeyName(section) ||
          !Trim(line.substr(close + 1)).empty()) {
        report("", "found `" + std::string(line) + "`, expected a section header `[NAME]`");
        continue;
      }
      if (const TirSection* first = tir.FindSection(section)) {
        report("[" + std::string(section) + "]",
               "duplicate section, first defined at line " + std::to_string(first->line));
      }
      tir.sections_.push_back(TirSection{std::string(section), line_number, {}, {}});
      continue;
    }

    // a quoted row is a table row whatever it holds
    const std::size_t equals =
        line.front() == '\'' || line.front() == '"' ? std::string_view::npos : line.find('=');
    if (equals == std::string_view::npos) {
      if (!tir.sections_.empty() && IsTableRow(line)) {
        tir.sections_.back().table_rows.emplace_back(line);
      } else {
        report("", "found `" + std::string(line) +
                       "`, expected `KEY = value`, a `[SECTION]` header or a comment");
      }
      continue;
    }

    const std::string_view key = Trim(line.substr(0, equals));
    std::string_view value = Trim(line.substr(equals + 1));
    if (tir.sections_.empty()) {
      report(std::string(key), "key outside any section, expected a `[SECTION]` header first");
      continue;
    }
    TirSection& section = tir.sections_.back();
    const std::string key_path = "[" + section.name + "]." + std::string(key);
    if (!IsKeyName(key)) {
      report(key_path, "found key `" + std::string(key) + "`, expected letters, digits and `_`");
      continue;
    }
    bool quoted = false;
    if (!value.empty() && (value.front() == '\'' || value.front() == '"')) {
      const char quote = value.front();
      const std::size_t end = value.find(quote, 1);
      if (end == std::string_view::npos) {
        report(key_path, "unterminated quoted string, expected a closing " + std::string(1, quote));
        continue;
      }
      if (!Trim(value.substr(end + 1)).empty()) {
        report(key_path, "found text after the quoted string, expected a comment (`$`) or nothing");
      }
      value = value.substr(1, end - 1);
      quoted = true;
    }
    for (const TirEntry& e : section.entries) {
      if (EqualsIgnoreCase(e.key, key)) {
        report(key_path, "duplicate key, first defined at line " + std::to_string(e.line));
        break;
      }
    }
    section.entries.push_back(TirEntry{std::string(key), std::string(value), quoted, line_number});
  }
  return tir;
}

const TirSection* TirFile::FindSection(std::string_view name) const {
  for (const TirSection& s : sections_) {
    if (EqualsIgnoreCase(s.name, name)) return &s;
  }
  return nullptr;
}

const TirEntry* TirFile::Find(std::string_view section, std::string_view key) const {
  const TirSection* s = FindSection(section);
  if (s == nullptr) return nullptr;
  for (const TirEntry& e : s->entries) {
    if (EqualsIgnoreCase(e.key, key)) return &e;
  }
  return nullptr;
}

}  // namespace omnisteer::plant
