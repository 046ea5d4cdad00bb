#pragma once
/// @file
/// The HTML report of a sweep results folder (sweep_folder.h; docs/report.md, "Sweep reports"):
/// one self-contained page like the run report (report_page.h: the same style sheet, plotly.js
/// bundle and RenderPage), with its own template and script (`web/sweep_report.html`,
/// `web/sweep_report.js`): the sweep's facts, a scatter plot of two chosen columns and the
/// sortable table of every row of results.csv.
///
/// The data object in `<script type="application/json" id="omnisteer-data">`:
///   {"format_version": 1, "kind": "sweep", "generator", "title", "folder",
///    "sweep": {"fingerprint", "run_count", "finished" (rows), "failed" (status ≠ passed),
///              "missing" (run_count − finished), "by_status": {<status>: rows},
///              "varied": [<key>, ...],
///              "sweep_file": the sweep file's path as given to `omnisteer sweep` (sweep.json's
///                            `sweep_file`), null for a folder written before it was recorded},
///    "columns": [{"name", "unit", "role" (run_id|varied|status|reason|seed|summary),
///                 "numeric": bool}, ...],
///    "default_x", "default_y": column indices (null when no column is numeric),
///    "rows": [[<cell>, ...], ...]}   one per row of results.csv, in its order; a cell of a
///                                    numeric column is a number (null when empty), else the text

#include <cstddef>
#include <filesystem>
#include <string>

#include "omnisteer/report/report_page.h"
#include "omnisteer/report/sweep_folder.h"

namespace omnisteer::report {

/// The data object described in the file comment, as JSON text; `title` empty: the folder name.
[[nodiscard]] std::string SweepDataJson(const SweepFolder& sweep, const std::string& title = "");

/// The whole page.
[[nodiscard]] std::string RenderSweepHtml(const SweepFolder& sweep, const ReportAssets& assets,
                                          const std::string& title = "");

/// What WriteSweepReport did.
struct SweepReportResult {
  SweepFolder sweep;      ///< as read
  std::size_t bytes = 0;  ///< size of the HTML file
};

/// Reads the sweep folder `dir` (ReadSweepFolder; InputError on bad input), loads the assets
/// (LoadReportAssets(PageKind::kSweep)) and writes the page to `out` atomically
/// (WriteTextAtomically): on any error an existing `out` is left as it was.
SweepReportResult WriteSweepReport(const std::filesystem::path& dir,
                                   const std::filesystem::path& out, const std::string& title = "");

}  // namespace omnisteer::report
