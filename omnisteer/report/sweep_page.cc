#include "omnisteer/report/sweep_page.h"

#include <charconv>
#include <map>
#include <nlohmann/json.hpp>
#include <system_error>

#include "omnisteer/files/atomic_file.h"

namespace omnisteer::report {

namespace {

const char* RoleName(SweepColumnRole role) {
  switch (role) {
    case SweepColumnRole::kRunId:
      return "run_id";
    case SweepColumnRole::kVaried:
      return "varied";
    case SweepColumnRole::kStatus:
      return "status";
    case SweepColumnRole::kReason:
      return "reason";
    case SweepColumnRole::kSeed:
      return "seed";
    case SweepColumnRole::kSummary:
      break;
  }
  return "summary";
}

nlohmann::json Cell(const std::string& text, bool numeric) {
  if (!numeric) return text;
  if (text.empty()) return nullptr;
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (*begin == '+') ++begin;
  long long i = 0;
  const auto ri = std::from_chars(begin, end, i);
  if (ri.ec == std::errc() && ri.ptr == end) return i;
  double v = 0.0;
  std::from_chars(begin, end, v);  // checked by ReadSweepFolder (the column is numeric)
  return v;
}

nlohmann::json Index(std::size_t i) {
  return i == kNoColumn ? nlohmann::json(nullptr) : nlohmann::json(i);
}

}  // namespace

std::string SweepDataJson(const SweepFolder& sweep, const std::string& title) {
  nlohmann::json d;
  d["format_version"] = 1;
  d["kind"] = "sweep";
  d["generator"] = "omnisteer 0.1.0";
  d["title"] = title.empty() ? sweep.name : title;
  d["folder"] = sweep.dir.string();
  nlohmann::json facts;
  facts["fingerprint"] = sweep.manifest.value("fingerprint", std::string());
  facts["run_count"] = sweep.run_count;
  facts["finished"] = sweep.rows.size();
  facts["failed"] = sweep.Failed();
  facts["missing"] = sweep.run_count - static_cast<long long>(sweep.rows.size());
  facts["from_records"] = sweep.rows_from_records;
  std::map<std::string, std::size_t> by_status;
  const std::size_t status = sweep.Column("status");
  for (const auto& row : sweep.rows) ++by_status[row[status]];
  facts["by_status"] = by_status;
  facts["varied"] = sweep.VariedKeys();
  // the sweep file as given to `omnisteer sweep` (for the rerun commands); null in a folder
  // written before the manifest held it
  const auto file = sweep.manifest.find("sweep_file");
  facts["sweep_file"] = file != sweep.manifest.end() && file->is_string() ? *file
                                                                          : nlohmann::json();
  d["sweep"] = facts;
  nlohmann::json columns = nlohmann::json::array();
  for (const SweepColumn& c : sweep.columns) {
    columns.push_back(
        {{"name", c.name}, {"unit", c.unit}, {"role", RoleName(c.role)}, {"numeric", c.numeric}});
  }
  d["columns"] = columns;
  const ScatterDefaults axes = DefaultScatterAxes(sweep);
  d["default_x"] = Index(axes.x);
  d["default_y"] = Index(axes.y);
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : sweep.rows) {
    nlohmann::json cells = nlohmann::json::array();
    for (std::size_t c = 0; c < row.size(); ++c)
      cells.push_back(Cell(row[c], sweep.columns[c].numeric));
    rows.push_back(std::move(cells));
  }
  d["rows"] = std::move(rows);
  return d.dump();
}

std::string RenderSweepHtml(const SweepFolder& sweep, const ReportAssets& assets,
                            const std::string& title) {
  return RenderPage(assets, "sweep " + (title.empty() ? sweep.name : title),
                    SweepDataJson(sweep, title));
}

SweepReportResult WriteSweepReport(const std::filesystem::path& dir,
                                   const std::filesystem::path& out, const std::string& title) {
  SweepReportResult result;
  result.sweep = ReadSweepFolder(dir);
  const ReportAssets assets = LoadReportAssets(PageKind::kSweep);
  const std::string html = RenderSweepHtml(result.sweep, assets, title);
  WriteTextAtomically(html, out);
  result.bytes = html.size();
  return result;
}

}  // namespace omnisteer::report
