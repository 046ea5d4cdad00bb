// End-to-end tests of `omnisteer report` and `omnisteer run --report`: exit codes, the files
// written and the messages for bad run folders; the report of a sweep results folder (a small
// real sweep of tests/integration/sweeps/small.yaml). Run from the project root (CTest sets it).

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "omnisteer/core/test/file_text.h"
#include "tests/integration/cli_runner.h"

namespace {

using omnisteer::test_support::ReadText;

namespace fs = std::filesystem;

using omnisteer::cli_test::Result;
using omnisteer::cli_test::RunCli;

fs::path TempDir(const std::string& name) {
  return omnisteer::cli_test::TempDir("report_cli_test", name);
}

// the data object embedded in a report
nlohmann::json EmbeddedData(const std::string& html) {
  const std::string marker = "id=\"omnisteer-data\">";
  const std::size_t begin = html.find(marker);
  if (begin == std::string::npos) return nullptr;
  const std::size_t end = html.find("</script>", begin);
  return nlohmann::json::parse(html.substr(begin + marker.size(), end - begin - marker.size()));
}

// one closed-loop run of the default manoeuvre per test process (CTest runs each test in its own
// process, in parallel: the folder is named after the test)
const fs::path& DefaultRun() {
  static const fs::path dir = [] {
    const fs::path d = TempDir(std::string("iso_") +
                               testing::UnitTest::GetInstance()->current_test_info()->name());
    const Result r = RunCli("run -q -o " + d.string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return d;
  }();
  return dir;
}

TEST(ReportCliTest, RunWritesWhatTheReportDraws) {
  const fs::path& dir = DefaultRun();
  const nlohmann::json run = nlohmann::json::parse(ReadText(dir / "run.json"));
  EXPECT_EQ(run["kind"], "closed_loop");
  EXPECT_EQ(run["vehicle"]["wheels"].size(), 4u);
  EXPECT_EQ(run["track"]["cones"].size(), 30u);  // ISO 3888-2 with the defaults
  // the limits the report draws: the controller's ±60 N m, the trajectory's 0.5 g, the motor
  EXPECT_EQ(run["limits"]["steering_torque_nm"]["max"], 60.0);
  EXPECT_EQ(run["limits"]["steering_torque_nm"]["min"], -60.0);
  EXPECT_EQ(run["limits"]["lateral_acceleration_g"], 0.5);
  EXPECT_EQ(run["vehicle"]["motor"]["peak_torque_nm"], 20.0);
  EXPECT_EQ(run["vehicle"]["motor"]["gear_ratio"], 7.0);
  const std::string reference = ReadText(dir / "reference.csv");
  EXPECT_EQ(reference.rfind("x,y,s,beta,v,t,tx,ty,curvature,cx,cy,a,user_point\n", 0), 0u);
}

TEST(ReportCliTest, ReportOfARealRunEmbedsEveryRowAndChannel) {
  const fs::path& dir = DefaultRun();
  const fs::path out = TempDir("out") / "iso.html";
  const Result r = RunCli("report " + dir.string() + " -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("report: " + out.string()), std::string::npos) << r.output;
  const std::string html = ReadText(out);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("plotly.js (basic - minified) v"),
            std::string::npos);                            // the bundle is inlined
  EXPECT_EQ(html.find("<script src"), std::string::npos);  // nothing is loaded from elsewhere
  const nlohmann::json data = EmbeddedData(html);
  ASSERT_TRUE(data.is_object());
  ASSERT_EQ(data["runs"].size(), 1u);
  const nlohmann::json& run = data["runs"][0];
  // every data row of timeseries.csv, every channel but t
  std::ifstream csv(dir / "timeseries.csv");
  std::string header, line;
  std::getline(csv, header);
  std::size_t rows = 0;
  while (std::getline(csv, line)) rows += line.empty() ? 0 : 1;
  const std::size_t columns =
      static_cast<std::size_t>(std::count(header.begin(), header.end(), ',')) + 1;
  EXPECT_EQ(run["rows"], rows);
  EXPECT_EQ(run["series"]["channels"].size(), columns - 1);
  EXPECT_EQ(run["series"]["points"], rows);  // a 20 s run at 5 ms is not thinned
  EXPECT_EQ(run["summary"]["termination"], "goal_reached");
  EXPECT_EQ(run["description"]["track"]["cones"].size(), 30u);
}

TEST(ReportCliTest, RunWithReportWritesItNextToTheResults) {
  const fs::path dir = TempDir("with_report");
  const Result r =
      RunCli("run scenarios/design/full_acceleration.yaml -q --report -o " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "report.html"));
  EXPECT_NE(r.output.find("report.html"), std::string::npos) << r.output;
  const nlohmann::json data = EmbeddedData(ReadText(dir / "report.html"));
  EXPECT_EQ(data["runs"][0]["kind"], "open_loop");
  EXPECT_TRUE(data["runs"][0]["reference"].is_null());
}

// the names in `dir`, sorted
std::vector<std::string> Names(const fs::path& dir) {
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// A run owns its folder: an open-loop study run into the folder of a closed-loop run leaves
// only its own files (no reference.csv of the lane change), and the report draws the study
TEST(ReportCliTest, ARunIntoAnEarlierRunsFolderLeavesOnlyItsOwnFiles) {
  const fs::path base = TempDir("replaced");
  const fs::path dir = base / "run";
  Result r = RunCli("run -q --report -o " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(Names(dir), (std::vector<std::string>{"reference.csv", "report.html", "run.json",
                                                  "summary.json", "timeseries.csv"}));
  r = RunCli("run scenarios/design/full_acceleration.yaml -q -o " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(Names(dir), (std::vector<std::string>{"run.json", "summary.json", "timeseries.csv"}));
  EXPECT_EQ(Names(base), (std::vector<std::string>{"run"}));  // no partial folder left
  r = RunCli("report " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json data = EmbeddedData(ReadText(dir / "report.html"));
  ASSERT_EQ(data["runs"].size(), 1u);
  const nlohmann::json& run = data["runs"][0];
  EXPECT_EQ(run["name"], "full_acceleration");
  EXPECT_EQ(run["kind"], "open_loop");
  EXPECT_TRUE(run["reference"].is_null());
  // the time series from t = 0: the 20 s study is 20 s long, 20 s / 5 ms + 1 rows
  EXPECT_EQ(run["duration_s"].get<double>(), 20.0);
  EXPECT_EQ(run["rows"], 4001);
  EXPECT_EQ(run["series"]["t"][0].get<double>(), 0.0);

  // a run that fails (a scenario the vehicle model refuses) leaves the earlier run as it was
  const std::string summary = ReadText(dir / "summary.json");
  std::ofstream(base / "bad.yaml") << "duration: 1\nvehicle: {mass: -1}\n";
  r = RunCli("run " + (base / "bad.yaml").string() + " -q -o " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(Names(dir), (std::vector<std::string>{"report.html", "run.json", "summary.json",
                                                  "timeseries.csv"}));
  EXPECT_EQ(ReadText(dir / "summary.json"), summary);
  EXPECT_EQ(Names(base), (std::vector<std::string>{"bad.yaml", "run"}));
}

// `-o` on a folder of the user's: refused with exit 2 naming it, nothing touched or left
TEST(ReportCliTest, ARunRefusesAFolderThatIsNotARunFolder) {
  const fs::path base = TempDir("foreign");
  const fs::path home = base / "home";
  fs::create_directories(home / "src");
  std::ofstream(home / "src" / "main.cc") << "int main() {}\n";
  std::ofstream(home / "summary.json") << "{\"mine\": 1}\n";
  Result r = RunCli("run scenarios/design/full_acceleration.yaml -q -o " + home.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error: -o: " + home.string() +
                          " is not empty and not a run folder: it holds 'src', which omnisteer "
                          "run does not write; nothing was changed"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(Names(home), (std::vector<std::string>{"src", "summary.json"}));
  EXPECT_EQ(ReadText(home / "src" / "main.cc"), "int main() {}\n");
  EXPECT_EQ(ReadText(home / "summary.json"), "{\"mine\": 1}\n");
  EXPECT_EQ(Names(base), (std::vector<std::string>{"home"}));
  // a plain file where the folder should be, and a parent that is a file
  std::ofstream(base / "file") << "x";
  r = RunCli("run scenarios/design/full_acceleration.yaml -q -o " + (base / "file").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find((base / "file").string() + " exists and is not a folder"),
            std::string::npos)
      << r.output;
  r = RunCli("run scenarios/design/full_acceleration.yaml -q -o " +
             (base / "file" / "run").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error: -o: cannot create the output directory " +
                          (base / "file" / "run").string()),
            std::string::npos)
      << r.output;
  EXPECT_EQ(Names(base), (std::vector<std::string>{"file", "home"}));
  EXPECT_EQ(ReadText(base / "file"), "x");
}

TEST(ReportCliTest, SeveralFoldersAreOverlaidAndNeedAnOutputFile) {
  const fs::path& dir = DefaultRun();
  const Result missing = RunCli("report " + dir.string() + " " + dir.string());
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("-o"), std::string::npos) << missing.output;
  const fs::path out = TempDir("overlay") / "both.html";
  const Result r = RunCli("report " + dir.string() + " " + dir.string() + " -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(EmbeddedData(ReadText(out))["runs"].size(), 2u);
}

TEST(ReportCliTest, BadOrMissingFilesAreExitTwoWithTheFileNamed) {
  const fs::path empty = TempDir("empty");
  Result r = RunCli("report " + empty.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find((empty / "summary.json").string() + ": missing"), std::string::npos)
      << r.output;

  r = RunCli("report " + (empty / "does_not_exist").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("run folder not found"), std::string::npos) << r.output;

  // a broken number in a copy of a real run: file, line and column
  const fs::path bad = TempDir("bad");
  for (const char* f : {"run.json", "reference.csv"}) fs::copy_file(DefaultRun() / f, bad / f);
  {
    // without the run's file list (a folder written by hand, or by an earlier version): the
    // edited file is read, not refused as another run's
    nlohmann::json summary = nlohmann::json::parse(ReadText(DefaultRun() / "summary.json"));
    summary.erase("files");
    std::ofstream(bad / "summary.json") << summary.dump(2);
  }
  std::ifstream in(DefaultRun() / "timeseries.csv");
  std::ofstream outcsv(bad / "timeseries.csv");
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (n == 4) {
      // the second cell of the third data row becomes "1e+"
      const std::size_t first = line.find(',');
      line = line.substr(0, first) + ",1e+" + line.substr(line.find(',', first + 1));
    }
    outcsv << line << '\n';
  }
  outcsv.close();
  std::ofstream(bad / "report.html") << "previous report";
  r = RunCli("report " + bad.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("timeseries.csv:4:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("'1e+' is not a number"), std::string::npos) << r.output;
  EXPECT_EQ(ReadText(bad / "report.html"), "previous report");  // a failed report destroys nothing
  EXPECT_FALSE(fs::exists(bad / "report.html.tmp"));
}

// `omnisteer report … --png` run with OMNISTEER_CHROMIUM=`chromium`: exit code and output
int ReportWithChromium(const fs::path& chromium, const std::string& args, std::string* output) {
  const std::string cmd = "env OMNISTEER_CHROMIUM=" + chromium.string() + " " + OMNISTEER_CLI +
                          std::string(" report ") + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return -1;
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, pipe)) > 0;) output->append(buf, n);
  return WEXITSTATUS(pclose(pipe));
}

// D4 of the reliability issue: files of two runs in one folder (each copied in by hand; a
// failed run leaves none: its folder is replaced only when complete) are refused, each named
TEST(ReportCliTest, AFolderMixingTheFilesOfTwoRunsIsRefused) {
  const fs::path base = TempDir("two_runs");
  const fs::path iso = base / "iso";
  const fs::path iso_again = base / "iso_again";
  const fs::path s_curve = base / "s_curve";
  ASSERT_EQ(RunCli("run -q scenarios/thesis/iso3888_2_robot.yaml -o " + iso.string()).exit_code, 0);
  ASSERT_EQ(
      RunCli("run -q scenarios/thesis/iso3888_2_robot.yaml -o " + iso_again.string()).exit_code,
      0);
  ASSERT_EQ(RunCli("run -q scenarios/thesis/s_curve_robot.yaml -o " + s_curve.string()).exit_code,
            0);
  const nlohmann::json summary = nlohmann::json::parse(ReadText(iso / "summary.json"));
  const std::string id = summary["run_id"];
  EXPECT_EQ(id.size(), std::string("20261224T041900Z-5f3a9c1e").size()) << id;
  EXPECT_EQ(nlohmann::json::parse(ReadText(iso / "run.json"))["run_id"], id);
  EXPECT_NE(nlohmann::json::parse(ReadText(iso_again / "summary.json"))["run_id"], id);
  for (const char* f : {"run.json", "reference.csv", "timeseries.csv"}) {
    EXPECT_EQ(summary["files"][f]["bytes"], fs::file_size(iso / f)) << f;
  }
  EXPECT_EQ(RunCli("report " + iso.string()).exit_code, 0);

  // the S-curve's time series in the ISO run's folder
  const fs::path mixed = base / "mixed";
  fs::copy(iso, mixed, fs::copy_options::recursive);
  fs::remove(mixed / "report.html");
  fs::copy_file(s_curve / "timeseries.csv", mixed / "timeseries.csv",
                fs::copy_options::overwrite_existing);
  Result r = RunCli("report " + mixed.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find((mixed / "timeseries.csv").string() + ": " +
                          std::to_string(fs::file_size(s_curve / "timeseries.csv")) + " bytes"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("but summary.json of run " + id + " lists"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(mixed / "report.html"));
  // run.json of another run of the same scenario (the same bytes but for its id)
  fs::copy_file(iso / "timeseries.csv", mixed / "timeseries.csv",
                fs::copy_options::overwrite_existing);
  fs::copy_file(iso_again / "run.json", mixed / "run.json", fs::copy_options::overwrite_existing);
  r = RunCli("report " + mixed.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find((mixed / "run.json").string() + ": "), std::string::npos) << r.output;
  // a listed file removed
  fs::copy_file(iso / "run.json", mixed / "run.json", fs::copy_options::overwrite_existing);
  fs::remove(mixed / "reference.csv");
  r = RunCli("report " + mixed.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find((mixed / "reference.csv").string() + ": missing"), std::string::npos)
      << r.output;
}

TEST(ReportCliTest, PngWithoutChromiumIsAClearFailure) {
  const fs::path& dir = DefaultRun();
  const fs::path out = TempDir("no_chromium");
  std::string output;
  const int code = ReportWithChromium(
      "/nonexistent/chromium",
      dir.string() + " -o " + (out / "r3.html").string() + " --png " + (out / "png3").string(),
      &output);
  EXPECT_EQ(code, 1) << output;
  EXPECT_NE(output.find("--png needs Chromium"), std::string::npos) << output;
  EXPECT_TRUE(fs::exists(out / "r3.html"));  // the HTML is written all the same
}

// a 1×1 PNG (RGBA, one transparent pixel) as the base64 of a data URL (70 bytes decoded)
const std::string kTinyPngBase64 =
    "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mNkYPhfDwAChwGA60e6kgAAAABJRU5ErkJggg"
    "==";

// A stand-in for Chromium's --dump-dom: prints a document with a <pre class="png-out"> of the
// tiny PNG for every figure of the URL's #pngs= list except `missing`, and the arguments it got.
fs::path FakeChromium(const fs::path& dir, const std::string& missing) {
  std::string text = R"(#!/bin/sh
echo "$@" > '@ARGUMENTS@'
for a in "$@"; do url="$a"; done
list=${url#*#pngs=}; list=${list%%&*}
echo '<html><body><main>'
for f in $(echo "$list" | tr ',' ' '); do
  [ "$f" = "@MISSING@" ] && continue
  echo "<pre class=\"png-out\" data-figure=\"$f\">data:image/png;base64,@PNG@</pre>"
done
echo '</main></body></html>'
)";
  const auto put = [&](const std::string& key, const std::string& value) {
    text.replace(text.find(key), key.size(), value);
  };
  put("@ARGUMENTS@", (dir / "arguments.txt").string());
  put("@MISSING@", missing);
  put("@PNG@", kTinyPngBase64);
  const fs::path script = dir / "fake_chromium";
  omnisteer::test_support::WriteText(script, text);
  fs::permissions(script, fs::perms::owner_all);
  return script;
}

TEST(ReportCliTest, PngExportDecodesTheImagesOfOneChromiumRun) {
  const fs::path& dir = DefaultRun();
  const fs::path out = TempDir("png_fake");
  std::string output;
  const int code = ReportWithChromium(
      FakeChromium(out, ""),
      dir.string() + " -o " + (out / "r.html").string() + " --png " + (out / "png").string(),
      &output);
  ASSERT_EQ(code, 0) << output;
  // one Chromium for all eleven figures of a closed-loop run, at 1400 × 800, DOM dumped
  const std::string arguments = ReadText(out / "arguments.txt");
  EXPECT_NE(arguments.find("--dump-dom"), std::string::npos) << arguments;
  EXPECT_NE(arguments.find("#pngs=path,path_detail,deviation,speed,body_angle,steering,"
                           "wheel_speed,torques,wheel_loads,slip,accelerations&w=1400&h=800"),
            std::string::npos)
      << arguments;
  const std::string png = ReadText(out / "png" / "speed.png");
  ASSERT_EQ(png.size(), 70u);  // the decoded bytes of kTinyPngBase64
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  EXPECT_EQ(png.substr(png.size() - 8, 4), "IEND");
  for (const char* f : {"path", "path_detail", "deviation", "body_angle", "steering", "wheel_speed",
                        "torques", "wheel_loads", "slip", "accelerations"}) {
    EXPECT_EQ(ReadText(out / "png" / (std::string(f) + ".png")), png) << f;
  }
}

TEST(ReportCliTest, AFigureChromiumDidNotRenderFailsAndKeepsTheEarlierImages) {
  const fs::path& dir = DefaultRun();
  const fs::path out = TempDir("png_fake_missing");
  const fs::path png = out / "png";
  fs::create_directories(png);
  omnisteer::test_support::WriteText(png / "path.png", "an earlier image");
  std::string output;
  const int code = ReportWithChromium(
      FakeChromium(out, "torques"),
      dir.string() + " -o " + (out / "r.html").string() + " --png " + png.string(), &output);
  EXPECT_EQ(code, 1) << output;
  EXPECT_NE(output.find("no image for figure 'torques'"), std::string::npos) << output;
  // the images are written only when all are there: the earlier file stays, no other appears
  EXPECT_EQ(ReadText(png / "path.png"), "an earlier image");
  EXPECT_FALSE(fs::exists(png / "speed.png"));
  EXPECT_TRUE(fs::exists(out / "r.html"));
}

// ------------------------------------------------------------------ sweep reports

// the sweep of tests/integration/sweeps/small.yaml (12 runs of a short straight, 3 of them
// rejected variants), once per test process
const fs::path& SmallSweep() {
  static const fs::path dir = [] {
    const fs::path d = TempDir(std::string("sweep_") +
                               testing::UnitTest::GetInstance()->current_test_info()->name());
    const Result r =
        RunCli("sweep tests/integration/sweeps/small.yaml -q --jobs 2 -o " + d.string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return d;
  }();
  return dir;
}

std::size_t DataLines(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::size_t n = 0;
  std::getline(in, line);
  while (std::getline(in, line)) n += line.empty() ? 0 : 1;
  return n;
}

TEST(ReportCliTest, ASweepFolderGivesASweepReportOfEveryRow) {
  const fs::path& dir = SmallSweep();
  const Result r = RunCli("report " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const fs::path out = dir / "sweep_report.html";
  EXPECT_NE(r.output.find("sweep report: " + out.string() + " (12 of 12 runs, 3 failed"),
            std::string::npos)
      << r.output;
  const std::string html = ReadText(out);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("plotly.js (basic - minified) v"), std::string::npos);
  EXPECT_EQ(html.find("<script src"), std::string::npos);
  EXPECT_NE(html.find("id=\"fig-scatter\""), std::string::npos);  // the sweep page
  const nlohmann::json data = EmbeddedData(html);
  ASSERT_TRUE(data.is_object());
  EXPECT_EQ(data["kind"], "sweep");
  EXPECT_EQ(data["sweep"]["run_count"], 12);
  EXPECT_EQ(data["sweep"]["finished"], 12);
  EXPECT_EQ(data["sweep"]["failed"], 3);
  EXPECT_EQ(data["sweep"]["by_status"], (nlohmann::json{{"bad_variant", 3}, {"passed", 9}}));
  EXPECT_EQ(data["sweep"]["varied"], (nlohmann::json{"trajectory.speed_kmh", "vehicle.mass"}));
  // the sweep file as given, for the rerun commands
  EXPECT_EQ(data["sweep"]["sweep_file"], "tests/integration/sweeps/small.yaml");
  ASSERT_EQ(data["rows"].size(), DataLines(dir / "results.csv"));
  const nlohmann::json manifest = nlohmann::json::parse(ReadText(dir / "sweep.json"));
  ASSERT_EQ(data["columns"].size(), manifest["header"].size());
  for (std::size_t i = 0; i < data["columns"].size(); ++i) {
    EXPECT_EQ(data["columns"][i]["name"], manifest["header"][i]);
  }
  const nlohmann::json& columns = data["columns"];
  EXPECT_EQ(columns[data["default_x"].get<std::size_t>()]["name"], "trajectory.speed_kmh");
  EXPECT_EQ(columns[data["default_x"].get<std::size_t>()]["unit"], "km/h");
  EXPECT_EQ(columns[data["default_y"].get<std::size_t>()]["name"], "max_abs_cross_track_error_m");
  EXPECT_EQ(columns[data["default_y"].get<std::size_t>()]["unit"], "m");
  // the rejected variants keep their reason
  std::size_t with_reason = 0;
  for (const auto& row : data["rows"]) {
    if (row[3] == "bad_variant") {
      EXPECT_NE(row[4].get<std::string>().find("vehicle.mass"), std::string::npos) << row;
      ++with_reason;
    }
  }
  EXPECT_EQ(with_reason, 3u);

  // -o and --title
  const fs::path named = TempDir("sweep_named") / "s.html";
  const Result o = RunCli("report " + dir.string() + " -o " + named.string() + " --title mine");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_EQ(EmbeddedData(ReadText(named))["title"], "mine");
}

TEST(ReportCliTest, ASweepFolderWithRunFoldersOrAnotherSweepIsExitTwo) {
  const fs::path& sweep = SmallSweep();
  const fs::path run = TempDir("sweep_mix_run");
  const Result made =
      RunCli("run tests/integration/sweeps/short_straight.yaml -q -o " + run.string());
  ASSERT_EQ(made.exit_code, 0) << made.output;
  const fs::path out = TempDir("sweep_mix") / "mixed.html";
  for (const std::string& args :
       {sweep.string() + " " + run.string(), run.string() + " " + sweep.string()}) {
    const Result r = RunCli("report " + args + " -o " + out.string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(
        r.output.find(sweep.string() + " is a sweep results folder (sweep.json, results.csv) and " +
                      run.string() + " is a run folder"),
        std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("expected `omnisteer report SWEEPDIR` or run folders only"),
              std::string::npos)
        << r.output;
  }
  const Result two =
      RunCli("report " + sweep.string() + " " + sweep.string() + " -o " + out.string());
  EXPECT_EQ(two.exit_code, 2) << two.output;
  EXPECT_NE(two.output.find("is another one"), std::string::npos) << two.output;
  EXPECT_FALSE(fs::exists(out));
}

// a sweep killed before it first wrote results.csv: the report's rows come from the run
// records, the same as the table's
TEST(ReportCliTest, ASweepWithoutItsTableIsReportedFromItsRecords) {
  const fs::path dir = TempDir("sweep_no_table");
  fs::copy(SmallSweep(), dir, fs::copy_options::recursive);
  fs::remove(dir / "sweep_report.html");
  Result r = RunCli("report " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string with_table = ReadText(dir / "sweep_report.html");
  fs::remove(dir / "results.csv");
  r = RunCli("report " + dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("(12 of 12 runs, 3 failed"), std::string::npos) << r.output;
  const std::string from_records = ReadText(dir / "sweep_report.html");
  // the rows handed to the page are the table's, cell for cell
  auto rows = [](const std::string& html) {
    const std::size_t at = html.find("\"rows\":");
    return at == std::string::npos ? std::string() : html.substr(at, html.find("]]", at) - at);
  };
  EXPECT_FALSE(rows(with_table).empty());
  EXPECT_EQ(rows(from_records), rows(with_table));
  EXPECT_NE(from_records.find("\"from_records\":12"), std::string::npos);
}

TEST(ReportCliTest, ASweepFolderWithAMissingOrCorruptFileIsExitTwoWithTheFileNamed) {
  const fs::path bad = TempDir("sweep_bad");
  fs::copy(SmallSweep(), bad, fs::copy_options::recursive);
  std::ofstream(bad / "sweep_report.html") << "previous report";
  fs::rename(bad / "results.csv", bad / "results.csv.saved");
  Result r;

  // a row cut short names its line
  {
    std::ifstream in(bad / "results.csv.saved");
    std::ofstream cut(bad / "results.csv");
    std::string line;
    for (int n = 1; std::getline(in, line); ++n)
      cut << (n == 5 ? line.substr(0, line.find(',', 3)) : line) << '\n';
  }
  r = RunCli("report " + bad.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find((bad / "results.csv").string() + ":5: found 2 cells, expected"),
            std::string::npos)
      << r.output;

  fs::rename(bad / "results.csv.saved", bad / "results.csv");
  std::ofstream(bad / "sweep.json") << "{\"run_count\": 12, \"header\": [";
  r = RunCli("report " + bad.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find((bad / "sweep.json").string() + ": is not JSON"), std::string::npos)
      << r.output;
  EXPECT_EQ(ReadText(bad / "sweep_report.html"), "previous report");
  EXPECT_FALSE(fs::exists(bad / "sweep_report.html.tmp"));
}

}  // namespace
