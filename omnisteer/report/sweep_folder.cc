#include "omnisteer/report/sweep_folder.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <set>
#include <system_error>
#include <utility>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/files/read_file.h"
#include "omnisteer/sweep/results_dir.h"
#include "omnisteer/sweep/variant_run.h"

namespace omnisteer::report {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void Fail(const std::string& file, int line, std::string message) {
  Problem p;
  p.file = file;
  p.line = line;
  p.message = std::move(message);
  throw InputError({p});
}

std::string ReadWhole(const fs::path& path, const std::string& what) {
  FileContents file = ReadWholeFile(path);
  if (file.failure == ReadFailure::kMissing) {
    Fail(path.string(), 0,
         "missing: " + what + " (expected a sweep results folder written by `omnisteer sweep`)");
  }
  if (file.failure != ReadFailure::kNone) Fail(path.string(), 0, file.reason);
  return std::move(file.text);
}

bool ParseNumber(const std::string& text, double* out) {
  if (text.empty()) return false;
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (*begin == '+') ++begin;
  const auto r = std::from_chars(begin, end, *out);
  return r.ec == std::errc() && r.ptr == end && std::isfinite(*out);
}

bool EndsWith(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

}  // namespace

bool IsSweepFolder(const fs::path& dir) {
  std::error_code ec;
  return fs::exists(dir / "sweep.json", ec) || fs::exists(dir / "results.csv", ec);
}

std::size_t SweepFolder::Column(std::string_view n) const {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i].name == n) return i;
  }
  return kNoColumn;
}

std::vector<std::string> SweepFolder::VariedKeys() const {
  std::vector<std::string> out;
  for (const SweepColumn& c : columns) {
    if (c.role == SweepColumnRole::kVaried) out.push_back(c.name);
  }
  return out;
}

std::size_t SweepFolder::Failed() const {
  const std::size_t status = Column("status");
  std::size_t n = 0;
  for (const auto& row : rows) n += (status != kNoColumn && row[status] != "passed") ? 1 : 0;
  return n;
}

std::string SweepColumnUnit(std::string_view name) {
  const std::size_t dot = name.rfind('.');
  const std::string_view last = dot == std::string_view::npos ? name : name.substr(dot + 1);
  // longest suffixes first: `_deg_s` before `_s`, `_mps2` before `_mps`
  static constexpr std::array<std::pair<std::string_view, std::string_view>, 15> kSuffixes{{
      {"_deg_s", "deg/s"},
      {"_rad_s", "rad/s"},
      {"_mps2", "m/s²"},
      {"_rads", "rad/s"},
      {"_mps", "m/s"},
      {"_kmh", "km/h"},
      {"_deg", "deg"},
      {"_rad", "rad"},
      {"_pct", "%"},
      {"_nm", "N m"},
      {"_kg", "kg"},
      {"_m", "m"},
      {"_s", "s"},
      {"_g", "g"},
      {"_n", "N"},
  }};
  for (const auto& [suffix, unit] : kSuffixes) {
    if (EndsWith(last, suffix) && last.size() > suffix.size()) return std::string(unit);
  }
  // scenario keys without a suffix are in SI units (docs/conventions.md)
  if (last == "mass") return "kg";
  return "";
}

SweepFolder ReadSweepFolder(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw InputError("DIR", "sweep folder not found: " + dir.string());
  }
  SweepFolder sweep;
  sweep.dir = dir;
  const fs::path normal = fs::absolute(dir).lexically_normal();
  sweep.name =
      normal.has_filename() ? normal.filename().string() : normal.parent_path().filename().string();

  // the manifest
  const fs::path manifest_path = dir / "sweep.json";
  const std::string manifest_file = manifest_path.string();
  const std::string manifest_text = ReadWhole(manifest_path, "the sweep's manifest");
  try {
    sweep.manifest = nlohmann::json::parse(manifest_text);
  } catch (const nlohmann::json::parse_error& e) {
    Fail(manifest_file, 0,
         std::string("is not JSON (") + e.what() +
             "), expected the manifest written by `omnisteer sweep`");
  }
  if (!sweep.manifest.is_object()) {
    Fail(manifest_file, 0,
         "found " + std::string(sweep.manifest.type_name()) +
             ", expected an object with fingerprint, run_count and header");
  }
  const nlohmann::json& count =
      sweep.manifest.contains("run_count") ? sweep.manifest["run_count"] : nlohmann::json();
  if (!count.is_number_integer() || count.get<long long>() < 0) {
    Fail(manifest_file, 0,
         "run_count: found " + (count.is_null() ? std::string("nothing") : count.dump()) +
             ", expected the number of runs (an integer ≥ 0)");
  }
  sweep.run_count = count.get<long long>();
  if (sweep.manifest.contains("name") && sweep.manifest["name"].is_string() &&
      !sweep.manifest["name"].get<std::string>().empty()) {
    sweep.name = sweep.manifest["name"].get<std::string>();
  }
  const nlohmann::json& header_json =
      sweep.manifest.contains("header") ? sweep.manifest["header"] : nlohmann::json();
  std::vector<std::string> header;
  bool header_ok = header_json.is_array() && !header_json.empty();
  for (const auto& h : header_json) {
    if (!h.is_string()) header_ok = false;
    if (header_ok) header.push_back(h.get<std::string>());
  }
  if (header_ok) {
    header_ok = header.front() == "run_id";
    for (const char* k : {"status", "reason", "seed"}) {
      bool found = false;
      for (const std::string& h : header) found = found || h == k;
      header_ok = header_ok && found;
    }
  }
  if (!header_ok) {
    Fail(manifest_file, 0,
         "header: found " + (header_json.is_null() ? std::string("nothing") : header_json.dump()) +
             ", expected the list of column names of results.csv (run_id, the varied keys, "
             "status, reason, seed, the summary fields)");
  }

  // the table
  // (a sweep killed in its first seconds has none yet: its rows are in the records)
  const fs::path table_path = dir / "results.csv";
  const std::string table_file = table_path.string();
  std::vector<int> lines{1};
  std::vector<std::vector<std::string>> rows{header};
  if (fs::exists(table_path, ec)) {
    const std::string table_text = ReadWhole(table_path, "the sweep's results table");
    lines.clear();
    rows = ParseCsvRows(table_text, table_file, &lines);
  }
  if (rows.empty()) {
    Fail(table_file, 1,
         "empty, expected the header line " + nlohmann::json(header).dump() + " of sweep.json");
  }
  if (rows.front() != header) {
    Fail(table_file, 1,
         "header " + nlohmann::json(rows.front()).dump() + " differs from the manifest's " +
             nlohmann::json(header).dump() + " (" + manifest_file +
             "): expected the table of this sweep");
  }
  bool seen_status = false;
  for (const std::string& h : header) {
    SweepColumn c;
    c.name = h;
    c.unit = SweepColumnUnit(h);
    if (h == "run_id") {
      c.role = SweepColumnRole::kRunId;
    } else if (!seen_status && h == "status") {
      c.role = SweepColumnRole::kStatus;
      seen_status = true;
    } else if (!seen_status) {
      c.role = SweepColumnRole::kVaried;
    } else if (h == "reason") {
      c.role = SweepColumnRole::kReason;
    } else if (h == "seed") {
      c.role = SweepColumnRole::kSeed;
    }
    sweep.columns.push_back(std::move(c));
  }
  std::set<long long> ids;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    std::vector<std::string>& row = rows[r];
    if (row.size() != header.size()) {
      Fail(table_file, lines[r],
           "found " + std::to_string(row.size()) + " cells, expected " +
               std::to_string(header.size()) + " as in the header");
    }
    double id = 0.0;
    if (!ParseNumber(row[0], &id) || id != std::floor(id) || id < 0 ||
        id >= static_cast<double>(sweep.run_count)) {
      Fail(table_file, lines[r],
           "run_id: found '" + row[0] + "', expected an integer in [0, " +
               std::to_string(sweep.run_count) + ") (run_count of sweep.json)");
    }
    if (!ids.insert(static_cast<long long>(id)).second) {
      Fail(table_file, lines[r], "run_id " + row[0] + " appears twice, expected one row per run");
    }
    sweep.rows.push_back(std::move(row));
  }
  // the runs finished since the table was last written (every 10 s or so): from their records,
  // as the sweep would write their rows; a damaged record is left out (a resume runs it again)
  for (const auto& [id, record] : sweep::LoadRunRecords(dir, sweep.run_count, false)) {
    if (ids.count(id) != 0) continue;
    std::vector<std::string> cells;
    try {
      cells = sweep::RecordCellsForHeader(record, header);
    } catch (const nlohmann::json::exception&) {
      continue;
    }
    ids.insert(id);
    sweep.rows.push_back(std::move(cells));
    ++sweep.rows_from_records;
  }
  if (sweep.rows_from_records > 0) {
    std::sort(sweep.rows.begin(), sweep.rows.end(),
              [](const std::vector<std::string>& a, const std::vector<std::string>& b) {
                double x = 0.0;
                double y = 0.0;
                ParseNumber(a[0], &x);
                ParseNumber(b[0], &y);
                return x < y;
              });
  }
  for (std::size_t c = 0; c < sweep.columns.size(); ++c) {
    SweepColumn& col = sweep.columns[c];
    if (col.role == SweepColumnRole::kStatus || col.role == SweepColumnRole::kReason) continue;
    bool numeric = true;
    bool any = false;
    for (const auto& row : sweep.rows) {
      if (row[c].empty()) continue;
      double v = 0.0;
      any = true;
      if (!ParseNumber(row[c], &v)) {
        numeric = false;
        break;
      }
    }
    col.numeric = numeric && any;
  }
  return sweep;
}

ScatterDefaults DefaultScatterAxes(const SweepFolder& sweep) {
  ScatterDefaults d;
  const auto& cols = sweep.columns;
  for (std::size_t i = 0; i < cols.size() && d.x == kNoColumn; ++i) {
    if (cols[i].role == SweepColumnRole::kVaried && cols[i].numeric) d.x = i;
  }
  for (std::size_t i = 1; i < cols.size() && d.x == kNoColumn; ++i) {
    if (cols[i].numeric) d.x = i;
  }
  const std::size_t preferred = sweep.Column("max_abs_cross_track_error_m");
  if (preferred != kNoColumn && cols[preferred].numeric) d.y = preferred;
  for (std::size_t i = 0; i < cols.size() && d.y == kNoColumn; ++i) {
    if (cols[i].role == SweepColumnRole::kSummary && cols[i].numeric && i != d.x) d.y = i;
  }
  for (std::size_t i = 1; i < cols.size() && d.y == kNoColumn; ++i) {
    if (cols[i].numeric && i != d.x) d.y = i;
  }
  return d;
}

}  // namespace omnisteer::report
