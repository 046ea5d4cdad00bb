#include "omnisteer/report/run_folder.h"

#include <charconv>
#include <cmath>
#include <system_error>
#include <utility>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/files/read_file.h"
#include "omnisteer/io/csv_table.h"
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

}  // namespace

TimeSeries ParseTimeSeriesCsv(std::string_view text, const std::string& file,
                              bool cut_at_non_finite, std::size_t* cut_row) {
  return io::ParseCsvTable(text, file, {.time_first = true, .cut_at_non_finite = cut_at_non_finite},
                           cut_row);
}

ReferencePoints ParseReferenceCsv(std::string_view text, const std::string& file) {
  const TimeSeries table = io::ParseCsvTable(text, file, {});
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
  const io::CsvWordColumn limit_column{"limit", &SpeedProfilePoints::names()};
  const TimeSeries table = io::ParseCsvTable(text, file, {.word_column = &limit_column});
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
