// `omnisteer report DIR [DIR2 …] [-o report.html] [--png OUTDIR]`: one self-contained HTML
// report of one or more run folders written by `omnisteer run` (several are overlaid), or of one
// sweep results folder written by `omnisteer sweep` (table and scatter plot), and optionally its
// main figures as PNG through headless Chromium (docs/report.md).

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "apps/omnisteer/command.h"
#include "omnisteer/core/diagnostics.h"
#include "omnisteer/report/png_export.h"
#include "omnisteer/report/report_page.h"
#include "omnisteer/report/sweep_page.h"

namespace omnisteer::cli {

namespace {

namespace fs = std::filesystem;

struct ReportCommandOptions {
  std::vector<std::string> dirs;
  std::string output;   // empty: DIR/report.html (one folder only)
  std::string png_dir;  // empty: no PNG
  std::size_t max_points = 4000;
  std::string title;
};

// a sweep folder is reported alone: name the folders and what each of them is
void CheckSweepAlone(const std::vector<std::string>& dirs) {
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    if (!report::IsSweepFolder(dirs[i])) continue;
    for (std::size_t j = 0; j < dirs.size(); ++j) {
      if (j == i) continue;
      std::error_code ec;
      const char* other = report::IsSweepFolder(dirs[j]) ? " is another one"
                          : fs::exists(fs::path(dirs[j]) / "summary.json", ec)
                              ? " is a run folder"
                              : " is not a sweep folder";
      throw InputError(
          "DIR", dirs[i] + " is a sweep results folder (sweep.json, results.csv) and " + dirs[j] +
                     other +
                     ": a sweep report takes exactly one sweep folder and nothing else; expected "
                     "`omnisteer report SWEEPDIR` or run folders only (timeseries.csv + "
                     "summary.json)");
    }
  }
}

std::optional<fs::path> ChromiumOrExplain() {
  std::optional<fs::path> chromium = report::FindChromium();
  if (!chromium) {
    std::fprintf(
        stderr,
        "error: --png needs Chromium, which was not found (looked for $OMNISTEER_CHROMIUM, "
        "then chromium, chromium-browser, google-chrome on PATH); on Debian: "
        "apt-get install chromium. The HTML report was written.\n");
  }
  return chromium;
}

void PrintPngs(const std::vector<fs::path>& files, const std::string& dir,
               std::chrono::steady_clock::time_point start) {
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::printf("png: %zu figures in %s (%.1f s)\n", files.size(), dir.c_str(), ms / 1e3);
  for (const fs::path& f : files) std::printf("  %s\n", f.string().c_str());
}

// the report of one sweep results folder; --png renders its scatter plot
int SweepReport(const ReportCommandOptions& o) {
  const fs::path out =
      o.output.empty() ? fs::path(o.dirs.front()) / "sweep_report.html" : fs::path(o.output);
  const auto start = std::chrono::steady_clock::now();
  const report::SweepReportResult result = report::WriteSweepReport(o.dirs.front(), out, o.title);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  const report::SweepFolder& s = result.sweep;
  std::printf("sweep report: %s (%zu of %lld runs, %zu failed; %.1f MB, %.0f ms)\n",
              out.string().c_str(), s.rows.size(), s.run_count, s.Failed(),
              static_cast<double>(result.bytes) / 1e6, ms);
  if (o.png_dir.empty()) return kExitOk;
  const std::optional<fs::path> chromium = ChromiumOrExplain();
  if (!chromium) return kExitFailure;
  report::PngOptions png;
  png.chromium = *chromium;
  const auto png_start = std::chrono::steady_clock::now();
  PrintPngs(report::RenderPngs(out, report::SweepFigures(), o.png_dir, png), o.png_dir, png_start);
  return kExitOk;
}

int Report(const ReportCommandOptions& o) {
  CheckSweepAlone(o.dirs);
  if (o.dirs.size() == 1 && report::IsSweepFolder(o.dirs.front())) return SweepReport(o);
  if (o.dirs.size() > 1 && o.output.empty()) {
    throw InputError("-o",
                     "several run folders are overlaid into one page: give its file with "
                     "-o FILE.html");
  }
  const fs::path out =
      o.output.empty() ? fs::path(o.dirs.front()) / "report.html" : fs::path(o.output);
  std::vector<fs::path> dirs(o.dirs.begin(), o.dirs.end());
  report::ReportOptions options;
  options.max_points = o.max_points;
  options.title = o.title;
  const auto start = std::chrono::steady_clock::now();
  const report::ReportResult result = report::WriteReport(dirs, out, options);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::printf("report: %s (%.1f MB, %.0f ms)\n", out.string().c_str(),
              static_cast<double>(result.bytes) / 1e6, ms);
  for (const report::RunFolder& r : result.runs) {
    for (const std::string& n : r.notes)
      std::printf("  note (%s): %s\n", r.name.c_str(), n.c_str());
  }
  if (o.png_dir.empty()) return kExitOk;

  const std::optional<fs::path> chromium = ChromiumOrExplain();
  if (!chromium) return kExitFailure;
  bool closed = false;
  bool profile = false;
  for (const report::RunFolder& r : result.runs) {
    closed = closed || r.kind == "closed_loop";
    profile = profile || r.speed_profile.has_value();
  }
  std::vector<std::string> figures = report::MainFigures(closed ? "closed_loop" : "open_loop");
  if (profile) figures.emplace_back("speed_profile");
  report::PngOptions png;
  png.chromium = *chromium;
  const auto png_start = std::chrono::steady_clock::now();
  PrintPngs(report::RenderPngs(out, figures, o.png_dir, png), o.png_dir, png_start);
  return kExitOk;
}

}  // namespace

CommandRunner RegisterReportCommand(CLI::App& app) {
  auto options = std::make_shared<ReportCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "report",
      "Write one self-contained HTML report (opens offline) of run folders written by "
      "`omnisteer run`: verdict, monitor events, the path seen from above with an animation, "
      "the time plots of the thesis; several folders are overlaid. Of a sweep results folder "
      "written by `omnisteer sweep` (sweep.json + results.csv): the sweep's facts, a scatter "
      "plot of any two columns and the sortable table. Exit 0: written, 2: a bad or missing "
      "file in a folder, 1: assets or Chromium missing.");
  sub->add_option("dirs", options->dirs,
                  "run folders (timeseries.csv + summary.json), or one sweep folder "
                  "(sweep.json + results.csv)")
      ->required()
      ->expected(1, -1);
  sub->add_option("-o,--output", options->output,
                  "the HTML file; default DIR/report.html, for a sweep DIR/sweep_report.html "
                  "(required with several folders)");
  sub->add_option("--png", options->png_dir,
                  "also render the main figures to OUTDIR/<figure>.png with headless Chromium "
                  "(of a sweep: scatter.png, the scatter plot with its default axes)");
  sub->add_option("--max-points", options->max_points,
                  "points per time-plot trace before min/max thinning for display (default 4000)")
      ->check(CLI::Range(std::size_t{4}, std::size_t{1000000}));
  sub->add_option("--title", options->title,
                  "page title (default: the run names; of a sweep its name)");
  return [options] { return Report(*options); };
}

}  // namespace omnisteer::cli
