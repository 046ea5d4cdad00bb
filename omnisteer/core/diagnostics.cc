#include "omnisteer/core/diagnostics.h"

#include <charconv>
#include <cstdio>

namespace omnisteer {

std::string Problem::ToString() const {
  std::string out;
  if (!file.empty()) {
    out += file;
    if (line > 0) {
      out += ':' + std::to_string(line);
      if (column > 0) out += ':' + std::to_string(column);
    }
    out += ": ";
  }
  if (!key_path.empty()) out += key_path + ": ";
  out += message;
  return out;
}

void Diagnostics::Add(std::string key_path, std::string message) {
  Problem p;
  p.key_path = std::move(key_path);
  p.message = std::move(message);
  problems_.push_back(std::move(p));
}

std::string FormatNumber(double value) {
  char buffer[64];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (error != std::errc()) return "?";
  return std::string(buffer, end);
}

std::string FormatSixDigits(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

Problem ProblemFromText(const std::string& text) {
  Problem p;
  const std::size_t colon = text.find(": ");
  if (colon != std::string::npos && text.find(' ') >= colon) {
    p.key_path = text.substr(0, colon);
    p.message = text.substr(colon + 2);
  } else {
    p.message = text;
  }
  return p;
}

void Diagnostics::AddTexts(const std::vector<std::string>& texts) {
  for (const std::string& text : texts) problems_.push_back(ProblemFromText(text));
}

void ThrowIfAnyText(const std::vector<std::string>& texts) {
  Diagnostics diagnostics;
  diagnostics.AddTexts(texts);
  diagnostics.ThrowIfAny();
}

namespace {
std::string Join(const std::vector<Problem>& problems) {
  std::string out;
  for (const Problem& p : problems) {
    if (!out.empty()) out += '\n';
    out += p.ToString();
  }
  return out;
}
}  // namespace

std::string Diagnostics::ToString() const { return Join(problems_); }

void Diagnostics::ThrowIfAny() const {
  if (!problems_.empty()) throw InputError(problems_);
}

InputError::InputError(std::vector<Problem> problems)
    : std::runtime_error(Join(problems)), problems_(std::move(problems)) {}

InputError::InputError(std::string key_path, std::string message)
    : InputError(std::vector<Problem>{Problem{{}, 0, 0, std::move(key_path), std::move(message)}}) {
}

}  // namespace omnisteer
