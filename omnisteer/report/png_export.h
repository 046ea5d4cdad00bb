#pragma once
/// @file
/// Rendering a report's figures to PNG through headless Chromium (Debian's `chromium` package),
/// for documents. One Chromium renders every figure: the page is opened as
/// `file://…/report.html#pngs=<figure>,<figure>,…&w=W&h=H`, where it draws the figures one after
/// the other at that size, turns each into a PNG with Plotly's own image export and puts it as a
/// data URL into the document (web/report.js, web/sweep_report.js); Chromium's `--dump-dom`
/// prints the document once the page is idle, and the tool decodes the images from it:
///   chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run
///            --disable-background-networking --disable-component-update --disable-sync
///            --hide-scrollbars --user-data-dir=<fresh temporary folder>
///            --window-size=W,H --virtual-time-budget=… --dump-dom URL
/// `--no-sandbox` because the tool is often run as root (CI) where Chromium's sandbox refuses
/// to start; the page is the tool's own local file and the network flags keep Chromium off the
/// network. No Node.js is needed at run time. (`#png=<figure>` draws one figure alone at the
/// window's size, for a screenshot by hand.)

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace omnisteer::report {

/// The figures `--png` renders: the path and the time figures of the run's kind
/// ("closed_loop" or "open_loop"), ids as in web/report.js.
[[nodiscard]] std::vector<std::string> MainFigures(const std::string& kind);

/// The figures `--png` renders of a sweep report: the scatter plot ("scatter",
/// web/sweep_report.js).
[[nodiscard]] std::vector<std::string> SweepFigures();

/// The Chromium binary: `$OMNISTEER_CHROMIUM` when set, else the first of chromium,
/// chromium-browser, google-chrome on PATH; nullopt when none is found.
[[nodiscard]] std::optional<std::filesystem::path> FindChromium();

struct PngOptions {
  std::filesystem::path chromium;  ///< the binary (FindChromium)
  int width = 1400;                ///< window and image size [px]
  int height = 800;
  double timeout_s = 90.0;  ///< per figure; Chromium is killed after this times their count
};

/// Renders `figures` of the report `html` into `out_dir/<figure>.png` (the folder is created);
/// returns the files written, in the order of `figures`. Throws std::runtime_error when Chromium
/// fails, times out or gives no image (with what Chromium printed), or when the report has no
/// such figure; the files are written only once every image is there.
std::vector<std::filesystem::path> RenderPngs(const std::filesystem::path& html,
                                              const std::vector<std::string>& figures,
                                              const std::filesystem::path& out_dir,
                                              const PngOptions& options);

}  // namespace omnisteer::report
