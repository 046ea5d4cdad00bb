#include "omnisteer/report/report_page.h"

#include <charconv>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "omnisteer/files/atomic_file.h"
#include "omnisteer/core/diagnostics.h"
#include "omnisteer/files/read_file.h"
#include "omnisteer/report/decimate.h"
#include "omnisteer/scenario/data_dir.h"

namespace omnisteer::report {

namespace {

namespace fs = std::filesystem;

std::string ReadAsset(const char* relative) {
  const std::optional<fs::path> found = FindDataFile(relative);
  if (!found) {
    std::string searched;
    for (const fs::path& p : DataSearchPaths()) searched += "\n  " + (p / relative).string();
    throw std::runtime_error(std::string("report asset ") + relative +
                             " not found; searched:" + searched +
                             "\n(in a source tree run `npm ci` in web/ — scripts/install-deps "
                             "does — or set OMNISTEER_DATA_DIR)");
  }
  FileContents file = ReadWholeFile(*found);
  if (file.failure != ReadFailure::kNone) {
    throw std::runtime_error("report asset " + found->string() + " " + file.reason);
  }
  return std::move(file.text);
}

// appends a number in JSON (null when not finite) with `digits` significant digits
void PutNumber(std::string* out, double v, int digits) {
  if (!std::isfinite(v)) {
    *out += "null";
    return;
  }
  if (v == 0.0) v = 0.0;  // no "-0"
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, digits);
  out->append(buf, r.ptr);
}

void PutArray(std::string* out, const std::vector<double>& v, int digits) {
  *out += '[';
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i > 0) *out += ',';
    PutNumber(out, v[i], digits);
  }
  *out += ']';
}

template <typename Pick>
void PutPicked(std::string* out, const std::vector<std::size_t>& rows, Pick pick, int digits) {
  *out += '[';
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (i > 0) *out += ',';
    PutNumber(out, pick(rows[i]), digits);
  }
  *out += ']';
}

std::string Quoted(const std::string& s) { return nlohmann::json(s).dump(); }

// wheel names: run.json's, else the suffixes of the delta_<w> channels
std::vector<std::string> WheelNames(const RunFolder& run) {
  std::vector<std::string> names;
  if (run.description.is_object()) {
    for (const auto& w : run.description["vehicle"]["wheels"]) {
      if (w.contains("name") && w["name"].is_string()) names.push_back(w["name"]);
    }
    if (!names.empty()) return names;
  }
  for (const Channel& c : run.series.channels) {
    if (c.name.rfind("delta_", 0) == 0 && c.name.rfind("delta_target_", 0) != 0 &&
        c.name.rfind("delta_rate_", 0) != 0) {
      names.push_back(c.name.substr(6));
    }
  }
  return names;
}

void PutRun(std::string* out, const RunFolder& run, const ReportOptions& o) {
  const TimeSeries& ts = run.series;
  const std::vector<double>& t = ts.channels.front().values;
  *out += "{\"name\":" + Quoted(run.name);
  *out += ",\"folder\":" + Quoted(run.dir.string());
  *out += ",\"kind\":" + Quoted(run.kind);
  *out += ",\"summary\":" + run.summary.dump();
  *out += ",\"description\":" +
          (run.description.is_null() ? std::string("null") : run.description.dump());
  *out += ",\"notes\":" + nlohmann::json(run.notes).dump();
  *out += ",\"rows\":" + std::to_string(ts.rows);
  *out += ",\"duration_s\":";
  PutNumber(out, t.back() - t.front(), 9);

  // time plots: min/max decimation on a shared time base
  const MinMaxPlan plan = PlanMinMax(ts.rows, o.max_points);
  *out += ",\"series\":{\"thinned\":";
  *out += plan.thinned ? "true" : "false";
  *out += ",\"points\":" + std::to_string(plan.size()) + ",\"t\":";
  PutArray(out, MinMaxTime(plan, t), 9);
  *out += ",\"channels\":[";
  for (std::size_t c = 1; c < ts.channels.size(); ++c) {
    const Channel& ch = ts.channels[c];
    if (c > 1) *out += ',';
    *out += "{\"name\":" + Quoted(ch.name) + ",\"unit\":" + Quoted(ch.unit) + ",\"y\":";
    PutArray(out, MinMaxValues(plan, ch.values), 6);
    *out += '}';
  }
  *out += "]}";

  // path and animation: real rows at a stride
  const std::vector<std::size_t> rows = StrideRows(ts.rows, o.max_frames);
  const Channel* x = ts.Find("x");
  const Channel* y = ts.Find("y");
  const Channel* yaw = ts.Find("yaw");
  *out += ",\"frames\":";
  if (x != nullptr && y != nullptr && yaw != nullptr) {
    *out += "{\"row\":[";
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (i > 0) *out += ',';
      *out += std::to_string(rows[i]);
    }
    *out += "],\"t\":";
    PutPicked(
        out, rows, [&](std::size_t r) { return t[r]; }, 9);
    *out += ",\"x\":";
    PutPicked(
        out, rows, [&](std::size_t r) { return x->values[r]; }, 8);
    *out += ",\"y\":";
    PutPicked(
        out, rows, [&](std::size_t r) { return y->values[r]; }, 8);
    *out += ",\"yaw\":";
    PutPicked(
        out, rows, [&](std::size_t r) { return yaw->values[r]; }, 8);
    *out += ",\"delta\":{";
    bool first = true;
    for (const std::string& w : WheelNames(run)) {
      const Channel* d = ts.Find("delta_" + w);
      if (d == nullptr) continue;
      if (!first) *out += ',';
      first = false;
      *out += Quoted(w) + ":";
      PutPicked(
          out, rows, [&](std::size_t r) { return d->values[r]; }, 7);
    }
    *out += "}}";
  } else {
    *out += "null";
  }

  // reference: the intermediate points at a stride, every user point
  *out += ",\"reference\":";
  if (run.reference) {
    const ReferencePoints& ref = *run.reference;
    std::vector<std::size_t> keep = StrideRows(ref.x.size(), o.max_points);
    std::vector<char> mark(ref.x.size(), 0);
    for (std::size_t i : keep) mark[i] = 1;
    for (std::size_t i = 0; i < ref.x.size(); ++i) {
      if (ref.user_point[i]) mark[i] = 1;
    }
    keep.clear();
    for (std::size_t i = 0; i < mark.size(); ++i) {
      if (mark[i]) keep.push_back(i);
    }
    *out += "{\"x\":";
    PutPicked(
        out, keep, [&](std::size_t r) { return ref.x[r]; }, 8);
    *out += ",\"y\":";
    PutPicked(
        out, keep, [&](std::size_t r) { return ref.y[r]; }, 8);
    *out += ",\"t\":";
    PutPicked(
        out, keep, [&](std::size_t r) { return ref.t[r]; }, 9);
    *out += ",\"user_point\":[";
    for (std::size_t i = 0; i < keep.size(); ++i) {
      if (i > 0) *out += ',';
      *out += ref.user_point[keep[i]] ? '1' : '0';
    }
    *out += "]}";
  } else {
    *out += "null";
  }

  // the fastest speed profile over s: at a stride, and every change of the binding limit (the
  // last point of one limit and the first of the next)
  *out += ",\"speed_profile\":";
  if (run.speed_profile && !run.speed_profile->s.empty()) {
    const SpeedProfilePoints& sp = *run.speed_profile;
    const std::size_t n = sp.s.size();
    std::vector<char> mark(n, 0);
    for (std::size_t i : StrideRows(n, o.max_points)) mark[i] = 1;
    for (std::size_t i = 1; i < n; ++i) {
      if (sp.limit[i] != sp.limit[i - 1]) mark[i - 1] = mark[i] = 1;
    }
    std::vector<std::size_t> keep;
    for (std::size_t i = 0; i < n; ++i) {
      if (mark[i]) keep.push_back(i);
    }
    *out += "{\"points\":" + std::to_string(n) +
            ",\"limit_names\":" + nlohmann::json(SpeedProfilePoints::names()).dump();
    const std::pair<const char*, const std::vector<double>*> columns[] = {
        {"s", &sp.s},         {"v", &sp.v}, {"v_given", &sp.v_given},
        {"v_max", &sp.v_max}, {"a", &sp.a}, {"t", &sp.t}};
    for (const auto& column : columns) {
      const char* name = column.first;
      const std::vector<double>& values = *column.second;
      *out += ",\"" + std::string(name) + "\":";
      PutPicked(
          out, keep, [&](std::size_t r) { return values[r]; }, name[0] == 's' ? 8 : 6);
    }
    *out += ",\"limit\":[";
    for (std::size_t i = 0; i < keep.size(); ++i) {
      if (i > 0) *out += ',';
      *out += std::to_string(sp.limit[keep[i]]);
    }
    // the shares of the path and the durations from every grid point, not the thinned ones:
    // interval k..k+1 is bound by the limit of point k; the given duration integrates ds/v over
    // the grid with v linear in time in each interval, 2Δs/(v_k + v_k+1)
    std::vector<double> share(SpeedProfilePoints::names().size(), 0.0);
    double given = 0.0;
    bool given_finite = true;
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const double ds = sp.s[i + 1] - sp.s[i];
      share[static_cast<std::size_t>(sp.limit[i])] += ds;
      if (ds > 0.0) {
        const double mean = sp.v_given[i] + sp.v_given[i + 1];
        if (mean > 0.0) {
          given += 2.0 * ds / mean;
        } else {
          given_finite = false;  // standing still over a distance
        }
      }
    }
    const double length = sp.s.back() - sp.s.front();
    *out += "],\"length_m\":";
    PutNumber(out, length, 8);
    *out += ",\"limit_share\":[";
    for (std::size_t k = 0; k < share.size(); ++k) {
      if (k > 0) *out += ',';
      PutNumber(out, length > 0.0 ? share[k] / length : 0.0, 6);
    }
    *out += "],\"duration_s\":";
    PutNumber(out, sp.t.back() - sp.t.front(), 9);
    *out += ",\"given_duration_s\":";
    PutNumber(out, given_finite ? given : NAN, 9);
    *out += '}';
  } else {
    *out += "null";
  }
  *out += '}';
}

std::string HtmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// text placed inside a <script> element must not end it or open an HTML comment there
std::string ScriptSafe(std::string s) {
  auto replace_all = [&](const std::string& from, const std::string& to) {
    for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) {
      s.replace(p, from.size(), to);
    }
  };
  replace_all("</script", "<\\/script");
  replace_all("</SCRIPT", "<\\/SCRIPT");
  replace_all("<!--", "<\\!--");
  return s;
}

}  // namespace

ReportAssets LoadReportAssets(PageKind kind) {
  ReportAssets a;
  a.html_template = ReadAsset(kind == PageKind::kSweep ? kSweepTemplateFile : kTemplateFile);
  a.style = ReadAsset(kStyleFile);
  a.script = ReadAsset(kind == PageKind::kSweep ? kSweepScriptFile : kScriptFile);
  a.plotly = ReadAsset(kPlotlyFile);
  return a;
}

std::string ReportDataJson(const std::vector<RunFolder>& runs, const ReportOptions& o) {
  std::string title = o.title;
  if (title.empty()) {
    for (const RunFolder& r : runs) title += (title.empty() ? "" : " vs ") + r.name;
  }
  std::string out =
      "{\"format_version\":1,\"generator\":\"omnisteer 0.1.0\",\"title\":" + Quoted(title) +
      ",\"max_points\":" + std::to_string(o.max_points) +
      ",\"max_frames\":" + std::to_string(o.max_frames) + ",\"runs\":[";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (i > 0) out += ',';
    PutRun(&out, runs[i], o);
  }
  out += "]}";
  return out;
}

std::string RenderPage(const ReportAssets& assets, const std::string& title,
                       const std::string& data) {
  const std::string& tpl = assets.html_template;
  std::string out;
  out.reserve(tpl.size() + assets.plotly.size() + data.size() + assets.script.size() +
              assets.style.size() + 1024);
  // one pass over the template: inserted text is never scanned for markers again
  std::size_t pos = 0;
  while (true) {
    const std::size_t open = tpl.find("{{", pos);
    if (open == std::string::npos) break;
    const std::size_t close = tpl.find("}}", open + 2);
    if (close == std::string::npos) break;
    const std::string key = tpl.substr(open + 2, close - open - 2);
    out.append(tpl, pos, open - pos);
    if (key == "TITLE") {
      out += HtmlEscape("omnisteer report: " + title);
    } else if (key == "STYLE") {
      out += assets.style;
    } else if (key == "PLOTLY") {
      out += ScriptSafe(assets.plotly);
    } else if (key == "DATA") {
      out += ScriptSafe(data);
    } else if (key == "SCRIPT") {
      out += ScriptSafe(assets.script);
    } else {
      out.append(tpl, open, close + 2 - open);  // not a marker of ours
    }
    pos = close + 2;
  }
  out.append(tpl, pos, std::string::npos);
  return out;
}

std::string RenderReportHtml(const std::vector<RunFolder>& runs, const ReportAssets& assets,
                             const ReportOptions& options) {
  if (runs.empty()) throw std::invalid_argument("RenderReportHtml: no run");
  std::string title = options.title;
  if (title.empty()) {
    for (const RunFolder& r : runs) title += (title.empty() ? "" : " vs ") + r.name;
  }
  return RenderPage(assets, title, ReportDataJson(runs, options));
}

ReportResult WriteReport(const std::vector<fs::path>& dirs, const fs::path& out,
                         const ReportOptions& options) {
  if (dirs.empty()) throw InputError("DIR", "no run folder given");
  ReportResult result;
  for (const fs::path& d : dirs) result.runs.push_back(ReadRunFolder(d));
  const ReportAssets assets = LoadReportAssets();
  const std::string html = RenderReportHtml(result.runs, assets, options);
  WriteTextAtomically(html, out);
  result.bytes = html.size();
  for (RunFolder& r : result.runs) r.series = TimeSeries{};
  return result;
}

}  // namespace omnisteer::report
