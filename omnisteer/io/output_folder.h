#pragma once
/// @file
/// The folder of one run (`omnisteer run … -o DIR`): a run owns its folder. Its files are
/// written into a fresh sibling of DIR, `.<name>.partial-<host>-<pid>-<n>` (hidden, next to DIR
/// so that the final rename stays on one file system), and that folder replaces DIR as a whole
/// only when every file is written (files/atomic_file.h ReplaceFolder). So
///   - DIR never mixes two runs: the files of an earlier run that this one does not write
///     (its `reference.csv`, its `timeseries.csv` under `--no-time-series`) are gone with it;
///   - a run that fails (a file it cannot write, an exception) leaves DIR as it was and removes
///     its partial folder; one killed outright leaves its partial folder, which the next run
///     into DIR from the same host removes once its process is gone;
///   - DIR may be absent (it is created, with its parents), empty, or a run folder; anything
///     else is refused before a file is written, so `-o ~` or `-o src` never deletes a user's
///     files.
///
/// A run folder here is a folder that holds only files `omnisteer run` writes
/// (kRunFolderFiles, and their `.tmp`) and is marked as one: `run.json` with
/// `"format": "omnisteer-run"`, or, from before run.json, `summary.json` with the `omnisteer`
/// version and a `termination`.

#include <array>
#include <filesystem>
#include <string>
#include <string_view>

namespace omnisteer::io {

/// The files a run folder may hold: what `omnisteer run` writes, and the report that
/// `omnisteer report DIR` writes into it.
inline constexpr std::array<std::string_view, 7> kRunFolderFiles = {
    "timeseries.csv", "summary.json",      "run.json",   "reference.csv",
    "speed_profile.csv", "timeseries.mat", "report.html"};

/// Why `dir` cannot be replaced by a run's folder, or empty when it can: it is absent, an empty
/// folder or a run folder (see the file comment). The text names `dir`, what it holds or is,
/// and what was expected.
[[nodiscard]] std::string WhyNotARunFolder(const std::filesystem::path& dir);

/// A run's folder being written. Not copyable; the partial folder is removed by the destructor
/// unless `Commit` moved it into place.
class RunOutputFolder {
 public:
  /// Checks `target` (WhyNotARunFolder), creates its parent folders and the partial folder;
  /// throws InputError under `option` (e.g. "-o") naming `target` when it is refused or the
  /// folders cannot be created. Nothing under `target` is changed.
  RunOutputFolder(std::filesystem::path target, std::string option);
  ~RunOutputFolder();
  RunOutputFolder(const RunOutputFolder&) = delete;
  RunOutputFolder& operator=(const RunOutputFolder&) = delete;

  /// Where the run writes its files until `Commit`.
  [[nodiscard]] const std::filesystem::path& path() const { return partial_; }
  /// The folder the user named, where the files are after `Commit`.
  [[nodiscard]] const std::filesystem::path& target() const { return target_; }

  /// Replaces `target` by the partial folder (checked again: a folder that changed into
  /// something else meanwhile is refused). Throws InputError when refused, std::runtime_error
  /// naming both folders when the move fails; either way `target` stays as it was.
  void Commit();

 private:
  std::filesystem::path target_;    // as given, for messages
  std::filesystem::path resolved_;  // absolute, symbolic links resolved: what is replaced
  std::filesystem::path partial_;
  std::string option_;
  bool committed_ = false;
};

}  // namespace omnisteer::io
