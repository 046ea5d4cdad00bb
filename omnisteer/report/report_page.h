#pragma once
/// @file
/// The HTML report of one or more run folders (docs/report.md): one self-contained file that
/// opens offline — the page template, its style sheet and script (`web/report.html`,
/// `web/report.css`, `web/report.js` in the source tree) and the plotly.js bundle (npm package
/// `plotly.js-basic-dist-min`, pinned in `web/package.json`) are inlined, followed by the data.
///
/// The data is one JSON object in `<script type="application/json" id="omnisteer-data">`, which
/// the page exposes as `window.omnisteerReport.data`:
///   {"format_version": 1, "generator", "title", "max_points", "max_frames",
///    "runs": [{"name", "folder", "kind", "summary" (summary.json), "description" (run.json or
///              null), "notes": [...], "rows" (rows in the file), "duration_s",
///              "series": {"thinned", "points", "t": [...],
///                         "channels": [{"name", "unit", "y": [...]}, ...]},   (decimate.h)
///              "frames": {"row": [...], "t", "x", "y", "yaw": [...], "delta": {<wheel>: [...]}},
///              "reference": null | {"x", "y": [...], "user_point": [0|1, ...]},
///              "speed_profile": null | {"points" (rows in the file), "limit_names": [...],
///                  "s", "v", "v_given", "v_max", "a", "t": [...],
///                  "limit": [index into limit_names, ...], "length_m",
///                  "limit_share": [share of the path per limit name], "duration_s",
///                  "given_duration_s" (∫ ds/v_given, null when v_given is 0 over a distance)}}]}
/// Every array in `series` has exactly `points` entries and is what the time plots draw; the
/// frames (path, animation) are real rows at a stride, the speed profile's grid points at a
/// stride with both sides of every change of the binding limit kept. Non-finite numbers are
/// written as null.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "omnisteer/report/run_folder.h"

namespace omnisteer::report {

/// The page's parts, each the text of one file.
struct ReportAssets {
  std::string html_template;  ///< with the markers {{TITLE}}, {{STYLE}}, {{PLOTLY}}, {{DATA}},
                              ///< {{SCRIPT}} (each at most once)
  std::string style;          ///< CSS
  std::string script;         ///< the page logic (JavaScript)
  std::string plotly;         ///< the plotly.js bundle
};

/// The asset files, relative to the data directories of scenario/data_dir.h (installed under
/// share/omnisteer/web/; in the source tree under web/).
inline constexpr const char* kTemplateFile = "web/report.html";
inline constexpr const char* kStyleFile = "web/report.css";
inline constexpr const char* kScriptFile = "web/report.js";
inline constexpr const char* kPlotlyFile =
    "web/node_modules/plotly.js-basic-dist-min/plotly-basic.min.js";
/// The sweep page's template and script (sweep_page.h); the style sheet and plotly.js are shared.
inline constexpr const char* kSweepTemplateFile = "web/sweep_report.html";
inline constexpr const char* kSweepScriptFile = "web/sweep_report.js";

/// Which page: the report of run folders or the report of a sweep results folder.
enum class PageKind { kRuns, kSweep };

/// Reads the four assets of `kind` through FindDataFile; throws std::runtime_error naming the
/// file that is missing and how to get it (`npm ci` in web/, which scripts/install-deps runs).
[[nodiscard]] ReportAssets LoadReportAssets(PageKind kind = PageKind::kRuns);

/// The page: `assets.html_template` with its markers filled in one pass — the title (HTML-escaped,
/// after "omnisteer report: "), the style, plotly.js, `data_json` and the script, each made safe
/// inside a <script> element. Shared by the run and the sweep page.
[[nodiscard]] std::string RenderPage(const ReportAssets& assets, const std::string& title,
                                     const std::string& data_json);

/// Options of the page.
struct ReportOptions {
  std::size_t max_points = 4000;  ///< per time-plot trace (decimate.h), ≥ 4
  std::size_t max_frames = 2000;  ///< poses of the path and the animation, ≥ 2
  std::string title;              ///< empty: from the run names
};

/// The data object described in the file comment, as JSON text.
[[nodiscard]] std::string ReportDataJson(const std::vector<RunFolder>& runs,
                                         const ReportOptions& options);

/// The whole page.
[[nodiscard]] std::string RenderReportHtml(const std::vector<RunFolder>& runs,
                                           const ReportAssets& assets,
                                           const ReportOptions& options);

/// What WriteReport did.
struct ReportResult {
  std::vector<RunFolder> runs;  ///< as read (without their data: `series` is emptied)
  std::size_t bytes = 0;        ///< size of the HTML file
};

/// Reads the run folders `dirs` (ReadRunFolder; InputError on bad input), loads the assets
/// (LoadReportAssets) and writes the page to `out` atomically (WriteTextAtomically, files/atomic_file.h): on any
/// error an existing `out` is left as it was.
ReportResult WriteReport(const std::vector<std::filesystem::path>& dirs,
                         const std::filesystem::path& out, const ReportOptions& options = {});

}  // namespace omnisteer::report
