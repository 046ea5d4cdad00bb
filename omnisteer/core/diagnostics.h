#pragma once
/// @file
/// Problems found in user input, collected all at once (docs/conventions.md, "Errors and
/// exit codes").
///
/// A `Validate`/`Read` function appends one `Problem` per defect to a
/// `Diagnostics` and throws `InputError` at the end when any was found, so the
/// user sees every problem of a file in one go. Each problem names where it is
/// (file, line and key path) , what was found and what was expected.

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace omnisteer {

/// One defect of a user input.
struct Problem {
  std::string file;      ///< file name, empty when the input is not a file
  int line = 0;          ///< 1-based line, 0 when unknown
  int column = 0;        ///< 1-based column, 0 when unknown
  std::string key_path;  ///< e.g. `waypoints[2].v`; empty for whole-file problems
  std::string message;   ///< what was found and what was expected

  /// `file:line:column: key_path: message`, leaving out the parts that are unknown.
  [[nodiscard]] std::string ToString() const;
};

/// A problem from the text of a `Validate` function, "key.path: message": the text before the
/// first ": " is the key path when it holds no space; otherwise the whole text is the message
/// and the key path is empty.
[[nodiscard]] Problem ProblemFromText(const std::string& text);

/// Throws `InputError` holding every "key.path: message" text of a `Validate` function
/// (`ProblemFromText`); nothing when there is none.
void ThrowIfAnyText(const std::vector<std::string>& texts);

/// The shortest text that reads back as `value` (std::to_chars: "0.1", "1e-09", "inf"), for a
/// message.
[[nodiscard]] std::string FormatNumber(double value);

/// `value` to six significant digits (printf "%.6g": "0.409", "-5", "nan"), for a message.
[[nodiscard]] std::string FormatSixDigits(double value);

/// An ordered collection of problems.
class Diagnostics {
 public:
  void Add(Problem problem) { problems_.push_back(std::move(problem)); }
  /// Adds a problem without file position.
  void Add(std::string key_path, std::string message);
  /// Adds every "key.path: message" text (`ProblemFromText`), in order.
  void AddTexts(const std::vector<std::string>& texts);

  [[nodiscard]] bool empty() const { return problems_.empty(); }
  [[nodiscard]] std::size_t size() const { return problems_.size(); }
  [[nodiscard]] const std::vector<Problem>& problems() const { return problems_; }

  /// One problem per line.
  [[nodiscard]] std::string ToString() const;

  /// Throws `InputError` holding every problem when there is any.
  void ThrowIfAny() const;

 private:
  std::vector<Problem> problems_;
};

/// Thrown for bad user input or API misuse; `what()` lists every problem, one per line.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Problem> problems);
  /// A single problem without position.
  InputError(std::string key_path, std::string message);
  [[nodiscard]] const std::vector<Problem>& problems() const { return problems_; }

 private:
  std::vector<Problem> problems_;
};

/// Thrown when an output file or folder cannot be created, written or moved into place (no
/// permission, a full disk, a missing folder); `what()` names the path and the system's reason.
/// The tool exits 4 for it, whichever command wrote (docs/conventions.md).
class OutputError : public std::runtime_error {
 public:
  OutputError(std::string path, const std::string& message)
      : std::runtime_error(message), path_(std::move(path)) {}
  /// The file or folder that could not be written.
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace omnisteer
