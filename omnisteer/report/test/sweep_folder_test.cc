#include "omnisteer/report/sweep_folder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/core/test/file_text.h"
#include "omnisteer/core/test/temp_dir.h"
#include "omnisteer/report/sweep_page.h"

namespace omnisteer::report {
namespace {

using test_support::WriteText;

namespace fs = std::filesystem;

constexpr char kHeader[] =
    "run_id,trajectory.speed_kmh,vehicle.mass,status,reason,seed,cones_hit,"
    "max_abs_cross_track_error_m,termination,time_to_goal_s";

const std::vector<std::string> kHeaderCells{
    "run_id",    "trajectory.speed_kmh",        "vehicle.mass", "status",        "reason", "seed",
    "cones_hit", "max_abs_cross_track_error_m", "termination",  "time_to_goal_s"};

// a sweep of 4 runs with 3 rows: one passed, one bad variant with a quoted reason, one fault
fs::path SmallSweep(const std::string& tag) {
  const fs::path dir = test_support::FreshTempDir("sweep_folder_" + tag);
  nlohmann::json m;
  m["omnisteer"] = "0.1.0";
  m["fingerprint"] = "abc123";
  m["run_count"] = 4;
  m["header"] = kHeaderCells;
  WriteText(dir / "sweep.json", m.dump(2));
  WriteText(dir / "results.csv",
            std::string(kHeader) + "\n" +
                "0,20,250,passed,,1,0,0.0123,goal_reached,12.5\n"
                "1,20,-5,bad_variant,\"vehicle.mass: found -5, expected > 0 (\"\"kg\"\")\",1,,,,\n"
                "3,45,350,monitor_fault,wheel lift,1,2,1.5e-1,monitor_fault,\n");
  return dir;
}

std::string SweepFolderError(const fs::path& dir) {
  try {
    (void)ReadSweepFolder(dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SweepFolderTest, UnitsComeFromTheColumnNames) {
  EXPECT_EQ(SweepColumnUnit("max_abs_cross_track_error_m"), "m");
  EXPECT_EQ(SweepColumnUnit("time_to_goal_s"), "s");
  EXPECT_EQ(SweepColumnUnit("max_lateral_acceleration_g"), "g");
  EXPECT_EQ(SweepColumnUnit("min_wheel_load_n"), "N");
  EXPECT_EQ(SweepColumnUnit("max_abs_steering_torque_nm"), "N m");
  EXPECT_EQ(SweepColumnUnit("final_speed_mps"), "m/s");
  EXPECT_EQ(SweepColumnUnit("trajectory.speed_kmh"), "km/h");
  EXPECT_EQ(SweepColumnUnit("max_abs_body_angle_error_rad"), "rad");
  EXPECT_EQ(SweepColumnUnit("max_abs_yaw_rate_deg_s"), "deg/s");
  EXPECT_EQ(SweepColumnUnit("final_yaw_deg"), "deg");
  EXPECT_EQ(SweepColumnUnit("vehicle.mass"), "kg");
  EXPECT_EQ(SweepColumnUnit("cones_hit"), "");
  EXPECT_EQ(SweepColumnUnit("road.friction.mu"), "");
  EXPECT_EQ(SweepColumnUnit("status"), "");  // not `_s`: no underscore
  EXPECT_EQ(SweepColumnUnit("min_wheel_load_wheel"), "");
  EXPECT_EQ(SweepColumnUnit("_m"), "");  // a suffix alone is no name
}

TEST(SweepFolderTest, CsvCellsFollowRfc4180) {
  std::vector<int> lines;
  const auto rows =
      ParseCsvRows("a,b,c\r\n1,\"x, \"\"y\"\"\",\n\n2,\"two\nlines\",z", "t.csv", &lines);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(rows[1], (std::vector<std::string>{"1", "x, \"y\"", ""}));
  EXPECT_EQ(rows[2], (std::vector<std::string>{"2", "two\nlines", "z"}));
  EXPECT_EQ(lines, (std::vector<int>{1, 2, 4}));
  try {
    (void)ParseCsvRows("a,b\n1,\"open\n", "t.csv");
    FAIL() << "an unterminated quote is an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.csv:2: a quoted cell is not closed"), std::string::npos)
        << e.what();
  }
  try {
    (void)ParseCsvRows("a,b\n\"x\"y,1\n", "t.csv");
    FAIL() << "text after a closing quote is an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.csv:2: text after the closing quote"),
              std::string::npos)
        << e.what();
  }
}

TEST(SweepFolderTest, ReadsTheManifestAndEveryRow) {
  const fs::path dir = SmallSweep("read");
  EXPECT_TRUE(IsSweepFolder(dir));
  EXPECT_FALSE(IsSweepFolder(dir / "runs"));
  const SweepFolder s = ReadSweepFolder(dir);
  EXPECT_EQ(s.run_count, 4);
  ASSERT_EQ(s.columns.size(), kHeaderCells.size());
  ASSERT_EQ(s.rows.size(), 3u);
  EXPECT_EQ(s.VariedKeys(), (std::vector<std::string>{"trajectory.speed_kmh", "vehicle.mass"}));
  EXPECT_EQ(s.Failed(), 2u);
  EXPECT_EQ(s.rows[1][4], "vehicle.mass: found -5, expected > 0 (\"kg\")");
  EXPECT_EQ(s.columns[s.Column("status")].role, SweepColumnRole::kStatus);
  EXPECT_EQ(s.columns[s.Column("seed")].role, SweepColumnRole::kSeed);
  EXPECT_TRUE(s.columns[s.Column("vehicle.mass")].numeric);
  EXPECT_TRUE(s.columns[s.Column("max_abs_cross_track_error_m")].numeric);
  EXPECT_FALSE(s.columns[s.Column("termination")].numeric);
  EXPECT_FALSE(s.columns[s.Column("reason")].numeric);
  EXPECT_EQ(s.columns[s.Column("time_to_goal_s")].unit, "s");
  const ScatterDefaults axes = DefaultScatterAxes(s);
  EXPECT_EQ(axes.x, s.Column("trajectory.speed_kmh"));
  EXPECT_EQ(axes.y, s.Column("max_abs_cross_track_error_m"));
}

TEST(SweepFolderTest, TheDataHandedToThePageHasTheFactsColumnsAndTypedCells) {
  const SweepFolder s = ReadSweepFolder(SmallSweep("json"));
  const nlohmann::json d = nlohmann::json::parse(SweepDataJson(s));
  EXPECT_EQ(d["kind"], "sweep");
  EXPECT_EQ(d["sweep"]["run_count"], 4);
  EXPECT_EQ(d["sweep"]["finished"], 3);
  EXPECT_EQ(d["sweep"]["failed"], 2);
  EXPECT_EQ(d["sweep"]["missing"], 1);
  EXPECT_EQ(d["sweep"]["fingerprint"], "abc123");
  EXPECT_EQ(d["sweep"]["by_status"],
            (nlohmann::json{{"bad_variant", 1}, {"monitor_fault", 1}, {"passed", 1}}));
  EXPECT_EQ(d["sweep"]["varied"], (nlohmann::json{"trajectory.speed_kmh", "vehicle.mass"}));
  ASSERT_EQ(d["columns"].size(), kHeaderCells.size());
  EXPECT_EQ(d["columns"][1], (nlohmann::json{{"name", "trajectory.speed_kmh"},
                                             {"unit", "km/h"},
                                             {"role", "varied"},
                                             {"numeric", true}}));
  EXPECT_EQ(d["columns"][3]["role"], "status");
  EXPECT_EQ(d["default_x"], 1);
  EXPECT_EQ(d["default_y"], 7);
  ASSERT_EQ(d["rows"].size(), 3u);
  EXPECT_EQ(d["rows"][0],
            (nlohmann::json{0, 20, 250, "passed", "", 1, 0, 0.0123, "goal_reached", 12.5}));
  EXPECT_TRUE(d["rows"][1][7].is_null());  // an empty numeric cell
  EXPECT_EQ(d["rows"][1][3], "bad_variant");
  EXPECT_DOUBLE_EQ(d["rows"][2][7].get<double>(), 0.15);
  EXPECT_EQ(d["title"], s.name);
  EXPECT_EQ(s.name, "omnisteer_sweep_folder_json_" + std::to_string(::getpid()));  // the folder's
}

TEST(SweepFolderTest, TheManifestsNameIsTheTitle) {
  const fs::path dir = SmallSweep("named");
  nlohmann::json m = nlohmann::json::parse(std::ifstream(dir / "sweep.json"));
  m["name"] = "speed_mass";
  WriteText(dir / "sweep.json", m.dump());
  const SweepFolder s = ReadSweepFolder(dir);
  EXPECT_EQ(s.name, "speed_mass");
  EXPECT_EQ(nlohmann::json::parse(SweepDataJson(s))["title"], "speed_mass");
  EXPECT_EQ(nlohmann::json::parse(SweepDataJson(s, "mine"))["title"], "mine");
}

// the sweep file of the manifest goes to the page for the rerun commands; a folder written
// before the manifest held it still reads, with null
TEST(SweepFolderTest, TheManifestsSweepFileIsOnThePage) {
  const fs::path dir = SmallSweep("sweep_file");
  nlohmann::json m = nlohmann::json::parse(std::ifstream(dir / "sweep.json"));
  m.erase("sweep_file");
  WriteText(dir / "sweep.json", m.dump());
  EXPECT_TRUE(nlohmann::json::parse(SweepDataJson(ReadSweepFolder(dir)))["sweep"]["sweep_file"]
                  .is_null());
  m["sweep_file"] = "scenarios/sweeps/speed mass.yaml";
  WriteText(dir / "sweep.json", m.dump());
  EXPECT_EQ(nlohmann::json::parse(SweepDataJson(ReadSweepFolder(dir)))["sweep"]["sweep_file"],
            "scenarios/sweeps/speed mass.yaml");
}

TEST(SweepFolderTest, TheSweepPageFillsItsOwnTemplate) {
  const SweepFolder s = ReadSweepFolder(SmallSweep("page"));
  ReportAssets a;
  a.html_template =
      "<title>{{TITLE}}</title><script id=\"omnisteer-data\">{{DATA}}</script>"
      "<script>{{SCRIPT}}</script>";
  a.script = "sweepPage();";
  const std::string html = RenderSweepHtml(s, a, "mine</script>");
  EXPECT_NE(html.find("<title>omnisteer report: sweep mine&lt;/script&gt;</title>"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("\"kind\":\"sweep\""), std::string::npos);
  EXPECT_NE(html.find("sweepPage();"), std::string::npos);
  EXPECT_EQ(html.find("mine</script>"), std::string::npos);  // cannot end the data element
}

TEST(SweepFolderTest, TheShippedSweepPageHasEveryMarkerAndSharesTheStyleAndPlotly) {
  const ReportAssets sweep = LoadReportAssets(PageKind::kSweep);
  const ReportAssets runs = LoadReportAssets(PageKind::kRuns);
  for (const char* marker : {"{{TITLE}}", "{{STYLE}}", "{{PLOTLY}}", "{{DATA}}", "{{SCRIPT}}"}) {
    const std::size_t at = sweep.html_template.find(marker);
    EXPECT_NE(at, std::string::npos) << marker;
    EXPECT_EQ(sweep.html_template.find(marker, at + 1), std::string::npos) << marker;
  }
  EXPECT_NE(sweep.html_template.find("id=\"fig-scatter\""), std::string::npos);
  EXPECT_NE(sweep.script.find("kind: 'sweep'"), std::string::npos);
  EXPECT_NE(sweep.script, runs.script);
  EXPECT_EQ(sweep.style, runs.style);
  EXPECT_EQ(sweep.plotly, runs.plotly);
}

// a run record as the sweep writes it (sweep/variant_run.h)
void WriteRecord(const fs::path& dir, long long id, const nlohmann::json& record) {
  char name[64];
  std::snprintf(name, sizeof name, "runs/%04lld/%06lld.json", id / 1000, id);
  fs::create_directories((dir / name).parent_path());
  WriteText(dir / name, record.dump(1));
}

nlohmann::json Record(long long id, double speed, const std::string& status, double error) {
  return {{"run_id", id},
          {"variant", {{"trajectory.speed_kmh", speed}, {"vehicle.mass", 300}}},
          {"status", status},
          {"reason", status == "passed" ? "" : "cones hit"},
          {"seed", 1},
          {"summary",
           {{"cones_hit", status == "passed" ? 0 : 3},
            {"max_abs_cross_track_error_m", error},
            {"termination", "goal_reached"},
            {"time_to_goal_s", nullptr},
            {"wall_time_s", 0.25}}}};
}

TEST(SweepFolderTest, RunsNotYetInTheTableComeFromTheirRecords) {
  // killed in its first seconds: a manifest and two records, no results.csv yet
  {
    const fs::path dir = SmallSweep("records_only");
    fs::remove(dir / "results.csv");
    WriteRecord(dir, 2, Record(2, 30, "passed", 0.05));
    WriteRecord(dir, 1, Record(1, 25, "monitor_fault", 0.5));
    WriteText(dir / "runs/0000/000003.json.tmp", "{\"run_id\": 3, \"sta");  // killed mid-write
    const SweepFolder s = ReadSweepFolder(dir);
    ASSERT_EQ(s.rows.size(), 2U);
    EXPECT_EQ(s.rows_from_records, 2);
    EXPECT_EQ(s.rows[0], (std::vector<std::string>{"1", "25", "300", "monitor_fault", "cones hit",
                                                   "1", "3", "0.5", "goal_reached", ""}));
    EXPECT_EQ(s.rows[1][0], "2");
    EXPECT_EQ(s.rows[1][3], "passed");
    EXPECT_EQ(s.Failed(), 1U);
    EXPECT_TRUE(s.columns[s.Column("max_abs_cross_track_error_m")].numeric);
    // a reader leaves a record being written alone
    EXPECT_TRUE(fs::exists(dir / "runs/0000/000003.json.tmp"));
  }
  // a table of three rows and records of runs finished after it: merged in run-id order; a
  // damaged record is left out
  {
    const fs::path dir = SmallSweep("records_after_table");
    WriteRecord(dir, 0, Record(0, 99, "passed", 9.0));  // in the table already: the table's row
    WriteRecord(dir, 2, Record(2, 30, "passed", 0.05));
    nlohmann::json damaged = Record(3, 45, "passed", 0.1);
    damaged["status"] = 7;
    WriteRecord(dir, 3, damaged);
    const SweepFolder s = ReadSweepFolder(dir);
    ASSERT_EQ(s.rows.size(), 4U);
    EXPECT_EQ(s.rows_from_records, 1);
    std::vector<std::string> ids;
    for (const auto& row : s.rows) ids.push_back(row[0]);
    EXPECT_EQ(ids, (std::vector<std::string>{"0", "1", "2", "3"}));
    EXPECT_EQ(s.rows[0][1], "20");             // the table's row, not the record's
    EXPECT_EQ(s.rows[3][3], "monitor_fault");  // the table's run 3, not the damaged record
    EXPECT_EQ(nlohmann::json::parse(SweepDataJson(s))["sweep"]["from_records"], 1);
  }
}

TEST(SweepFolderTest, MissingOrCorruptFilesNameTheFile) {
  {
    const fs::path dir = SmallSweep("no_manifest");
    fs::remove(dir / "sweep.json");
    EXPECT_TRUE(IsSweepFolder(dir));
    EXPECT_NE(SweepFolderError(dir).find((dir / "sweep.json").string() + ": missing"),
              std::string::npos)
        << SweepFolderError(dir);
  }
  {
    const fs::path dir = SmallSweep("bad_json");
    WriteText(dir / "sweep.json", "{\"run_count\": 4,");
    EXPECT_NE(SweepFolderError(dir).find((dir / "sweep.json").string() + ": is not JSON"),
              std::string::npos)
        << SweepFolderError(dir);
  }
  {
    const fs::path dir = SmallSweep("no_header");
    WriteText(dir / "sweep.json", "{\"run_count\": 4, \"fingerprint\": \"x\"}");
    EXPECT_NE(SweepFolderError(dir).find(
                  "sweep.json: header: found nothing, expected the list of column"),
              std::string::npos)
        << SweepFolderError(dir);
  }
  {
    const fs::path dir = SmallSweep("bad_count");
    WriteText(dir / "sweep.json",
              nlohmann::json{{"run_count", "four"}, {"header", kHeaderCells}}.dump());
    EXPECT_NE(SweepFolderError(dir).find("run_count: found \"four\", expected the number of runs"),
              std::string::npos)
        << SweepFolderError(dir);
  }
  {
    const fs::path dir = SmallSweep("other_header");
    WriteText(dir / "results.csv", "run_id,status,reason,seed\n0,passed,,1\n");
    EXPECT_NE(SweepFolderError(dir).find(
                  "results.csv:1: header [\"run_id\",\"status\",\"reason\",\"seed\"] "
                  "differs from the manifest's"),
              std::string::npos)
        << SweepFolderError(dir);
  }
  {
    const fs::path dir = SmallSweep("short_row");
    WriteText(dir / "results.csv", std::string(kHeader) + "\n0,20,250,passed,,1,0\n");
    EXPECT_NE(
        SweepFolderError(dir).find("results.csv:2: found 7 cells, expected 10 as in the header"),
        std::string::npos)
        << SweepFolderError(dir);
  }
  {
    const fs::path dir = SmallSweep("bad_id");
    WriteText(dir / "results.csv", std::string(kHeader) +
                                       "\n0,20,250,passed,,1,0,0.1,goal_reached,1\n"
                                       "7,20,250,passed,,1,0,0.1,goal_reached,1\n");
    EXPECT_NE(SweepFolderError(dir).find(
                  "results.csv:3: run_id: found '7', expected an integer in [0, 4)"),
              std::string::npos)
        << SweepFolderError(dir);
  }
  {
    const fs::path dir = SmallSweep("twice");
    WriteText(dir / "results.csv", std::string(kHeader) +
                                       "\n0,20,250,passed,,1,0,0.1,goal_reached,1\n"
                                       "0,20,250,passed,,1,0,0.1,goal_reached,1\n");
    EXPECT_NE(SweepFolderError(dir).find("results.csv:3: run_id 0 appears twice"),
              std::string::npos)
        << SweepFolderError(dir);
  }
  EXPECT_NE(SweepFolderError("/nonexistent/sweep").find("sweep folder not found"),
            std::string::npos);
}

TEST(SweepFolderTest, AFailedReportLeavesAnExistingFileAsItWas) {
  const fs::path dir = SmallSweep("atomic");
  WriteText(dir / "results.csv", std::string(kHeader) + "\n0,20\n");  // a row cut short
  WriteText(dir / "sweep_report.html", "previous");
  EXPECT_THROW((void)WriteSweepReport(dir, dir / "sweep_report.html"), InputError);
  std::ifstream in(dir / "sweep_report.html");
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "previous");
  EXPECT_FALSE(fs::exists(dir / "sweep_report.html.tmp"));
}

}  // namespace
}  // namespace omnisteer::report
