#include "omnisteer/report/run_folder.h"

#include <charconv>
#include <cmath>
#include <system_error>
#include <utility>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/files/read_file.h"
#include "omnisteer/io/run_files.h"
#include "omnisteer/trajectory/speed_profile.h"

namespace omnisteer::report {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void Fail(const std::string& file, int line, int column, std::string message) {
  Problem p;
  p.file = file;
  p.line = line;
  p.column = column;
  p.message = std::move(message);
  throw InputError({p});
}

std::string ReadFile(const fs::path& path, const std::string& what) {
  FileContents file = ReadWholeFile(path);
  if (file.failure == ReadFailure::kMissing) {
    Fail(path.string(), 0, 0,
         "missing: " + what + " (expected the folder to be written by `omnisteer run`)");
  }
  if (file.failure != ReadFailure::kNone) Fail(path.string(), 0, 0, file.reason);
  return std::move(file.text);
}

std::string Shown(std::string_view cell) {
  std::string s(cell.substr(0, 40));
  if (cell.size() > 40) s += "…";
  return "'" + s + "'";
}

// splits `line` at commas into `cells` (views into `line`) with their 1-based columns
void SplitCells(std::string_view line, std::vector<std::string_view>* cells,
                std::vector<int>* columns) {
  cells->clear();
  columns->clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
    cells->push_back(line.substr(start, end - start));
    columns->push_back(static_cast<int>(start) + 1);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
}

// one line after the other, without the line end (\n or \r\n)
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}
  bool Next(std::string_view* line) {
    if (pos_ >= text_.size()) return false;
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    std::string_view l = text_.substr(pos_, end - pos_);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    pos_ = end + 1;
    ++number_;
    *line = l;
    return true;
  }
  [[nodiscard]] int number() const { return number_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int number_ = 0;
};

// a number cell; `finite` false for nan/inf (which from_chars accepts)
bool ParseNumber(std::string_view cell, double* value) {
  while (!cell.empty() && cell.front() == ' ') cell.remove_prefix(1);
  while (!cell.empty() && cell.back() == ' ') cell.remove_suffix(1);
  if (cell.empty()) return false;
  if (cell.front() == '+') cell.remove_prefix(1);
  const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), *value);
  return r.ec == std::errc() && r.ptr == cell.data() + cell.size();
}

}  // namespace

const Channel* TimeSeries::Find(std::string_view name) const {
  for (const Channel& c : channels) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

namespace {

// a column of words from a fixed list in a table of numbers: each cell is stored as the index of
// its word in `words`
struct WordColumn {
  std::string_view name;
  const std::vector<std::string>* words = nullptr;
};

std::string Joined(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

// a CSV table of numbers with a `name[unit]` header; with `time_first` the first column must be
// `t` and strictly increasing; with `word_column` that column holds words of its list
TimeSeries ParseTable(std::string_view text, const std::string& file, bool time_first,
                      bool cut_at_non_finite, std::size_t* cut_row,
                      const WordColumn* word_column = nullptr) {
  if (cut_row != nullptr) *cut_row = 0;
  LineReader reader(text);
  std::string_view line;
  if (!reader.Next(&line) || line.empty()) {
    Fail(file, 1, 1, "empty file, expected a header row `t[s],…` and rows of numbers");
  }
  std::vector<std::string_view> cells;
  std::vector<int> columns;
  SplitCells(line, &cells, &columns);
  TimeSeries ts;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    std::string_view c = cells[i];
    Channel ch;
    const std::size_t open = c.find('[');
    if (open != std::string_view::npos) {
      if (c.back() != ']') {
        Fail(file, 1, columns[i],
             "header cell " + Shown(c) + ": expected `name[unit]` (a closing ']')");
      }
      ch.name = std::string(c.substr(0, open));
      ch.unit = std::string(c.substr(open + 1, c.size() - open - 2));
    } else {
      ch.name = std::string(c);
    }
    if (ch.name.empty()) Fail(file, 1, columns[i], "header cell " + Shown(c) + ": empty name");
    for (const Channel& other : ts.channels) {
      if (other.name == ch.name) {
        Fail(file, 1, columns[i], "channel '" + ch.name + "' appears twice in the header");
      }
    }
    ts.channels.push_back(std::move(ch));
  }
  if (time_first && ts.channels.front().name != "t") {
    Fail(file, 1, 1, "first header cell is " + Shown(cells.front()) + ", expected the time `t[s]`");
  }
  const std::size_t n = ts.channels.size();
  std::size_t word_index = n;  // none
  if (word_column != nullptr) {
    for (std::size_t i = 0; i < n; ++i) {
      if (ts.channels[i].name == word_column->name) word_index = i;
    }
  }
  const std::size_t estimate = text.size() / (n * 8 + 1) + 1;
  for (Channel& c : ts.channels) c.values.reserve(estimate);

  std::vector<double> row(n);
  double last_t = -INFINITY;
  while (reader.Next(&line)) {
    if (line.empty()) {
      // only trailing empty lines are allowed
      std::string_view rest;
      while (reader.Next(&rest)) {
        if (!rest.empty()) Fail(file, reader.number() - 1, 1, "empty line inside the data");
      }
      break;
    }
    SplitCells(line, &cells, &columns);
    if (cells.size() != n) {
      Fail(file, reader.number(), 1,
           "row has " + std::to_string(cells.size()) + " cells, expected " + std::to_string(n) +
               " (one per header column)");
    }
    bool non_finite = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (i == word_index) {
        const std::vector<std::string>& words = *word_column->words;
        std::size_t w = 0;
        while (w < words.size() && words[w] != cells[i]) ++w;
        if (w == words.size()) {
          Fail(file, reader.number(), columns[i],
               "column '" + ts.channels[i].name + "': " + Shown(cells[i]) + ", expected one of " +
                   Joined(words));
        }
        row[i] = static_cast<double>(w);
        continue;
      }
      if (!ParseNumber(cells[i], &row[i])) {
        Fail(file, reader.number(), columns[i],
             "column '" + ts.channels[i].name + "': " + Shown(cells[i]) +
                 " is not a number, expected a decimal number");
      }
      if (!std::isfinite(row[i])) {
        if (!cut_at_non_finite) {
          Fail(file, reader.number(), columns[i],
               "column '" + ts.channels[i].name + "': " + Shown(cells[i]) +
                   ", expected a finite number");
        }
        non_finite = true;
      }
    }
    if (non_finite) {
      if (cut_row != nullptr) *cut_row = static_cast<std::size_t>(reader.number());
      break;
    }
    if (time_first && !(row[0] > last_t)) {
      Fail(file, reader.number(), 1,
           "time " + std::string(cells[0]) +
               " s does not increase (previous row: " + std::to_string(last_t) + " s)");
    }
    last_t = row[0];
    for (std::size_t i = 0; i < n; ++i) ts.channels[i].values.push_back(row[i]);
    ++ts.rows;
  }
  if (ts.rows == 0) {
    Fail(file, 2, 1, "no data rows after the header, expected at least one row of numbers");
  }
  return ts;
}

}  // namespace

TimeSeries ParseTimeSeriesCsv(std::string_view text, const std::string& file,
                              bool cut_at_non_finite, std::size_t* cut_row) {
  return ParseTable(text, file, true, cut_at_non_finite, cut_row);
}

ReferencePoints ParseReferenceCsv(std::string_view text, const std::string& file) {
  const TimeSeries table = ParseTable(text, file, false, false, nullptr);
  const Channel* x = table.Find("x");
  const Channel* y = table.Find("y");
  const Channel* t = table.Find("t");
  const Channel* flag = table.Find("user_point");
  if (x == nullptr || y == nullptr || t == nullptr || flag == nullptr) {
    Fail(file, 1, 1, "header lacks x, y, t or user_point, expected x,y,s,beta,v,t,…,user_point");
  }
  ReferencePoints ref;
  ref.x = x->values;
  ref.y = y->values;
  ref.t = t->values;
  ref.user_point.reserve(flag->values.size());
  for (double f : flag->values) ref.user_point.push_back(f != 0.0 ? 1 : 0);
  return ref;
}

const std::vector<std::string>& SpeedProfilePoints::names() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> names;
    for (int l = static_cast<int>(SpeedLimit::kUserPoint);
         l <= static_cast<int>(SpeedLimit::kWheelLoad); ++l) {
      names.emplace_back(SpeedLimitName(static_cast<SpeedLimit>(l)));
    }
    return names;
  }();
  return kNames;
}

SpeedProfilePoints ParseSpeedProfileCsv(std::string_view text, const std::string& file) {
  const WordColumn limit_column{"limit", &SpeedProfilePoints::names()};
  const TimeSeries table = ParseTable(text, file, false, false, nullptr, &limit_column);
  const char* const wanted[] = {"s", "v", "v_given", "v_max", "a", "t", "limit"};
  const Channel* found[7] = {};
  for (int i = 0; i < 7; ++i) {
    found[i] = table.Find(wanted[i]);
    if (found[i] == nullptr) {
      Fail(file, 1, 1,
           std::string("header lacks '") + wanted[i] +
               "', expected s,v,v_given,v_max,a,t,limit (io::SpeedProfileCsv)");
    }
  }
  SpeedProfilePoints p;
  p.s = found[0]->values;
  p.v = found[1]->values;
  p.v_given = found[2]->values;
  p.v_max = found[3]->values;
  p.a = found[4]->values;
  p.t = found[5]->values;
  p.limit.reserve(found[6]->values.size());
  for (double l : found[6]->values) p.limit.push_back(static_cast<int>(l));
  // data rows are the lines 2, 3, … (no empty line inside the data)
  for (std::size_t i = 1; i < p.s.size(); ++i) {
    if (p.s[i] < p.s[i - 1]) {
      Fail(file, static_cast<int>(i) + 2, 1,
           "s " + std::to_string(p.s[i]) + " m decreases (previous row: " +
               std::to_string(p.s[i - 1]) + " m), expected arc length from the start upwards");
    }
  }
  return p;
}

RunFolder ReadRunFolder(const fs::path& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) Fail(dir.string(), 0, 0, "run folder not found");
  if (!fs::is_directory(dir, ec)) {
    Fail(dir.string(), 0, 0, "is not a folder, expected a run folder written by `omnisteer run`");
  }
  RunFolder run;
  run.dir = dir;

  const fs::path summary_path = dir / "summary.json";
  const std::string summary_text = ReadFile(summary_path, "summary.json");
  try {
    run.summary = nlohmann::json::parse(summary_text);
  } catch (const nlohmann::json::parse_error& e) {
    Fail(summary_path.string(), 0, 0, std::string("not valid JSON: ") + e.what());
  }
  if (!run.summary.is_object()) {
    Fail(summary_path.string(), 1, 1, "expected a JSON object (the run summary)");
  }
  if (!run.summary.contains("termination") || !run.summary["termination"].is_string()) {
    Fail(summary_path.string(), 0, 0,
         "no string `termination`: not a summary written by `omnisteer run`");
  }
  run.name = run.summary.value("scenario", std::string());
  if (run.name.empty()) run.name = fs::absolute(dir).lexically_normal().filename().string();
  if (run.name.empty()) run.name = "run";
  run.kind =
      run.summary.value("mode", std::string()) == "closed_loop" ? "closed_loop" : "open_loop";

  // a summary.json that names its run lists the size and hash of the run's other files
  // (io/run_files.h): each one read must be the one listed, or the folder mixes two runs
  const nlohmann::json* listed = nullptr;
  std::string run_id;
  if (run.summary.contains("run_id") && run.summary["run_id"].is_string() &&
      run.summary.contains("files") && run.summary["files"].is_object()) {
    run_id = run.summary["run_id"].get<std::string>();
    listed = &run.summary["files"];
  }
  auto check_stamp = [&](const std::string& name, const fs::path& path, const std::string& text) {
    if (listed == nullptr) return;
    const nlohmann::json stamp = io::FileStamp(text);
    if (!listed->contains(name)) {
      Fail(path.string(), 0, 0,
           "is not a file of run " + run_id + " (summary.json does not list it): files of two "
           "runs, expected one run's folder (run it again)");
    }
    if ((*listed)[name] != stamp) {
      Fail(path.string(), 0, 0,
           stamp["bytes"].dump() + " bytes (fnv1a64 " + stamp["fnv1a64"].get<std::string>() +
               "), but summary.json of run " + run_id + " lists " +
               (*listed)[name].value("bytes", nlohmann::json()).dump() + " bytes (fnv1a64 " +
               (*listed)[name].value("fnv1a64", std::string("?")) +
               "): files of two runs, expected one run's folder (run it again)");
    }
  };

  const fs::path csv_path = dir / "timeseries.csv";
  const std::string csv_text = ReadFile(csv_path, "timeseries.csv");
  check_stamp("timeseries.csv", csv_path, csv_text);
  const bool ended_non_finite = run.summary["termination"] == "non_finite_state";
  std::size_t cut_row = 0;
  run.series = ParseTimeSeriesCsv(csv_text, csv_path.string(), ended_non_finite, &cut_row);
  if (cut_row > 0) {
    run.notes.push_back("the run ended on a non-finite state: timeseries.csv line " +
                        std::to_string(cut_row) + " and after are not shown");
  }

  const fs::path description_path = dir / "run.json";
  if (fs::exists(description_path, ec)) {
    const std::string description_text = ReadFile(description_path, "run.json");
    check_stamp("run.json", description_path, description_text);
    try {
      run.description = nlohmann::json::parse(description_text);
    } catch (const nlohmann::json::parse_error& e) {
      Fail(description_path.string(), 0, 0, std::string("not valid JSON: ") + e.what());
    }
    if (!run.description.is_object() || !run.description.contains("vehicle") ||
        !run.description["vehicle"].contains("wheels") ||
        !run.description["vehicle"]["wheels"].is_array()) {
      Fail(description_path.string(), 0, 0,
           "expected an object with vehicle.wheels (io/run_description.h)");
    }
    // both files describe one run: a folder mixing two runs' files is refused
    const std::string described = run.description.value("scenario", std::string());
    const std::string summarised = run.summary.value("scenario", std::string());
    if (!described.empty() && !summarised.empty() && described != summarised) {
      Fail(description_path.string(), 0, 0,
           "describes the run of scenario '" + described + "', but summary.json is of '" +
               summarised + "': files of two runs, expected one run's folder (run it again)");
    }
    if (run.description.value("kind", std::string()) == "closed_loop") run.kind = "closed_loop";
  } else {
    run.notes.push_back(
        "no run.json: the robot is drawn with the thesis robot's dimensions and no cones are "
        "shown");
  }

  // the reference is the file run.json names (required then); null there: the run has none,
  // and a reference.csv in the folder is not its own; no run.json or no reference_file key:
  // reference.csv when there is one
  std::string reference_name = "reference.csv";
  bool reference_required = false;
  if (run.description.is_object() && run.description.contains("reference_file")) {
    const nlohmann::json& named = run.description["reference_file"];
    if (named.is_null()) {
      reference_name.clear();
    } else if (named.is_string() && !named.get<std::string>().empty() &&
               fs::path(named.get<std::string>()).filename() ==
                   fs::path(named.get<std::string>())) {
      reference_name = named.get<std::string>();
      reference_required = true;
    } else {
      Fail(description_path.string(), 0, 0,
           "reference_file is " + named.dump() + ", expected null or a file name in the folder");
    }
  }
  const fs::path reference_path =
      dir / (reference_name.empty() ? std::string("reference.csv") : reference_name);
  const bool reference_there = fs::exists(reference_path, ec);
  if (!reference_name.empty() && reference_there) {
    const std::string reference_text = ReadFile(reference_path, reference_name);
    check_stamp(reference_name, reference_path, reference_text);
    run.reference = ParseReferenceCsv(reference_text, reference_path.string());
  } else if (reference_required) {
    Fail(reference_path.string(), 0, 0,
         "missing: run.json names it as the run's reference (expected the folder to be written "
         "by `omnisteer run`)");
  } else if (reference_name.empty() && reference_there) {
    run.notes.push_back(
        "reference.csv is not shown: run.json says this run has no reference (the file is not "
        "this run's)");
  } else if (run.kind == "closed_loop") {
    run.notes.push_back("no reference.csv: the user and intermediate points are not shown");
  }
  // the fastest speed profile: the file run.json names (speed_profile_file); without that key
  // the run drove the given speeds
  if (run.description.is_object() && run.description.contains("speed_profile_file") &&
      !run.description["speed_profile_file"].is_null()) {
    const nlohmann::json& named = run.description["speed_profile_file"];
    if (!named.is_string() || named.get<std::string>().empty() ||
        fs::path(named.get<std::string>()).filename() != fs::path(named.get<std::string>())) {
      Fail(
          description_path.string(), 0, 0,
          "speed_profile_file is " + named.dump() + ", expected null or a file name in the folder");
    }
    const std::string profile_name = named.get<std::string>();
    const fs::path profile_path = dir / profile_name;
    if (fs::exists(profile_path, ec)) {
      const std::string profile_text = ReadFile(profile_path, profile_name);
      check_stamp(profile_name, profile_path, profile_text);
      run.speed_profile = ParseSpeedProfileCsv(profile_text, profile_path.string());
    } else {
      run.notes.push_back("no " + profile_name +
                          ": run.json names it as the run's fastest speed profile; the speed "
                          "profile figure is not shown");
    }
  }
  // a listed file the folder lacks
  if (listed != nullptr) {
    for (const auto& [name, stamp] : listed->items()) {
      if (!fs::exists(dir / name, ec)) {
        Fail((dir / name).string(), 0, 0,
             "missing, but summary.json of run " + run_id + " lists it (" +
                 stamp.value("bytes", nlohmann::json()).dump() +
                 " bytes): expected the run's whole folder");
      }
    }
  }
  return run;
}

}  // namespace omnisteer::report
