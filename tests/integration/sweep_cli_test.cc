// `omnisteer sweep` and `omnisteer limit` end to end: the results table, failing variants as rows,
// resume after a kill, a DIR of another sweep refused, and the limit search on a monotone
// condition. The sweeps are of a short closed-loop straight (tests/integration/sweeps/), a few
// tens of milliseconds per run. Run from the project root (CTest sets the working directory).

#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "omnisteer/core/test/file_text.h"
#include "tests/integration/cli_runner.h"

extern char** environ;

namespace {

using omnisteer::test_support::ReadText;

namespace fs = std::filesystem;

using omnisteer::cli_test::Result;
using omnisteer::cli_test::RunCli;

fs::path TempDir(const std::string& name) { return omnisteer::cli_test::TempDir("sweep", name); }

std::vector<std::string> Lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// the cells of a CSV line (quoted cells hold no line break in results.csv)
std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cells.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cells.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  return cells;
}

std::size_t Column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

// run id -> last write time of each record file
std::map<std::string, fs::file_time_type> RecordFiles(const fs::path& dir) {
  std::map<std::string, fs::file_time_type> out;
  if (!fs::exists(dir / "runs")) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir / "runs")) {
    if (e.is_regular_file() && e.path().extension() == ".json") {
      out[e.path().filename().string()] = fs::last_write_time(e.path());
    }
  }
  return out;
}

constexpr char kSmall[] = "tests/integration/sweeps/small.yaml";
constexpr char kResume[] = "tests/integration/sweeps/resume.yaml";

TEST(SweepCliTest, WritesOneRowPerRunWithFailingVariantsRecordedWithTheirReason) {
  const fs::path dir = TempDir("small");
  const Result r = RunCli(std::string("sweep ") + kSmall + " -o " + dir.string() + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<std::string> lines = Lines(dir / "results.csv");
  ASSERT_EQ(lines.size(), 13u) << r.output;
  const std::vector<std::string> header = Cells(lines[0]);
  ASSERT_GE(header.size(), 8u);
  EXPECT_EQ(std::vector<std::string>(header.begin(), header.begin() + 6),
            (std::vector<std::string>{"run_id", "trajectory.speed_kmh", "vehicle.mass", "status",
                                      "reason", "seed"}));
  const std::size_t termination = Column(header, "termination");
  const std::size_t cones = Column(header, "max_abs_cross_track_error_m");
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> c = Cells(lines[i]);
    ASSERT_EQ(c.size(), header.size()) << lines[i];
    const long long id = static_cast<long long>(i) - 1;
    EXPECT_EQ(c[0], std::to_string(id));
    // run id = speed index * 4 + mass index, the first variation slowest
    EXPECT_EQ(c[1], std::vector<std::string>({"4", "6", "8"})[static_cast<std::size_t>(id / 4)]);
    EXPECT_EQ(c[2], std::vector<std::string>({"250", "296.09", "-5", "350"})[id % 4]);
    if (id % 4 == 2) {
      EXPECT_EQ(c[3], "bad_variant") << lines[i];
      EXPECT_NE(c[4].find("vehicle.mass"), std::string::npos) << lines[i];
      EXPECT_EQ(c[termination], "");
    } else {
      EXPECT_EQ(c[3], "passed") << lines[i];
      EXPECT_EQ(c[termination], "goal_reached") << lines[i];
      EXPECT_LT(std::stod(c[cones]), 0.05) << lines[i];
    }
  }
  EXPECT_NE(r.output.find("rows by status                     bad_variant 3, passed 9"),
            std::string::npos)
      << r.output;
  // not a terminal: plain progress lines
  EXPECT_NE(r.output.find("sweep: 12/12 runs (100.0%)"), std::string::npos) << r.output;
  EXPECT_EQ(RecordFiles(dir).size(), 12u);

  // one thread gives the same table, cell for cell
  const fs::path one = TempDir("small_one_thread");
  const Result r1 = RunCli(std::string("sweep ") + kSmall + " -o " + one.string() + " --jobs 1 -q");
  ASSERT_EQ(r1.exit_code, 0) << r1.output;
  EXPECT_EQ(ReadText(one / "results.csv"), ReadText(dir / "results.csv"));

  // a rerun finds everything done and recomputes nothing
  const auto before = RecordFiles(dir);
  const Result again = RunCli(std::string("sweep ") + kSmall + " -o " + dir.string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("12 runs, 12 resumed, 0 run now"), std::string::npos) << again.output;
  EXPECT_EQ(RecordFiles(dir), before);
  EXPECT_EQ(ReadText(one / "results.csv"), ReadText(dir / "results.csv"));

  // the directory of this sweep does not take another one
  const Result other = RunCli(std::string("sweep ") + kResume + " -o " + dir.string() + " -q");
  EXPECT_EQ(other.exit_code, 2) << other.output;
  EXPECT_NE(other.output.find("holds the results of another sweep"), std::string::npos)
      << other.output;
}

// `--export N` prints run N as a complete scenario; `omnisteer run` of it reproduces the row
// (its summary figures equal the table's cells, which hold them in shortest round-trip form).
TEST(SweepCliTest, AnExportedRunReproducesItsRow) {
  const fs::path dir = TempDir("export");
  const Result sweep = RunCli(std::string("sweep ") + kSmall + " -o " + dir.string() + " -q");
  ASSERT_EQ(sweep.exit_code, 0) << sweep.output;
  const std::vector<std::string> lines = Lines(dir / "results.csv");
  const std::vector<std::string> header = Cells(lines[0]);
  const std::vector<std::string> row = Cells(lines[1 + 7]);  // speed 6, mass 350
  const Result exported = RunCli(std::string("sweep ") + kSmall + " --export 7");
  ASSERT_EQ(exported.exit_code, 0) << exported.output;
  EXPECT_NE(exported.output.find("#   vehicle.mass = 350"), std::string::npos) << exported.output;
  EXPECT_NE(exported.output.find("#   trajectory.speed_kmh = 6"), std::string::npos);
  const fs::path file = dir / "run_7.yaml";
  std::ofstream(file) << exported.output;
  const Result run = RunCli("run -q -o " + (dir / "run_7").string() + " " + file.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json summary = nlohmann::json::parse(ReadText(dir / "run_7" / "summary.json"));
  for (const char* key : {"time_to_goal_s", "max_abs_cross_track_error_m", "drive_energy_wh",
                          "min_wheel_load_n"}) {
    EXPECT_EQ(summary[key].get<double>(), std::stod(row[Column(header, key)])) << key;
  }
  // a run the sweep does not have: exit 2 with the range
  const Result beyond = RunCli(std::string("sweep ") + kSmall + " --export 12");
  EXPECT_EQ(beyond.exit_code, 2);
  EXPECT_NE(beyond.output.find("--export: found run 12, expected 0 to 11"), std::string::npos)
      << beyond.output;
  // a bad variant (mass -5) is refused with the key
  const Result bad = RunCli(std::string("sweep ") + kSmall + " --export 2");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("vehicle.mass"), std::string::npos) << bad.output;
}

TEST(SweepCliTest, AKeyOutsideTheScenarioIsExitTwoNamingTheLine) {
  const fs::path dir = TempDir("unknown_key");
  const Result r = RunCli("sweep tests/integration/sweeps/unknown_key.yaml -o " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown_key.yaml:6:10: trajectory.sped_kmh: is not a key of the scenario"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "results.csv"));
}

// The sweep file's own mistakes do not hide the base scenario's unknown key: both at once,
// each at its file and line, exit 2.
TEST(SweepCliTest, TheSweepFilesAndTheBaseScenariosProblemsComeAtOnce) {
  const fs::path dir = TempDir("file_and_base");
  std::ofstream(dir / "base.yaml") << "duration: 1\nvehicle:\n  mas: 300\n"
                                      "trajectory: {generator: straight, length: 5, speed_kmh: 6}\n";
  std::ofstream(dir / "sweep.yaml") << "base: base.yaml\n"
                                       "variations:\n"
                                       "  - key: duration\n"
                                       "    values: [1, 2]\n"
                                       "    colour: red\n";
  const Result r =
      RunCli("sweep " + (dir / "sweep.yaml").string() + " -o " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find((dir / "sweep.yaml").string() +
                          ":5:5: variations[0].colour: unknown key; expected one of: key, values, "
                          "grid, random, group"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find((dir / "base.yaml").string() +
                          ":3:3: vehicle.mas: in the base scenario: unknown key; did you mean "
                          "'mass'? expected one of: mass, "),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "results.csv"));
}

TEST(SweepCliTest, ResumesAfterAKillWithoutDuplicateOrMissingRows) {
  const fs::path dir = TempDir("resume");
  const std::string out = dir.string();
  std::vector<std::string> args{OMNISTEER_CLI, "sweep", kResume, "-o", out, "--jobs", "1", "-q"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, OMNISTEER_CLI, nullptr, nullptr, argv.data(), environ), 0);
  // kill it once a few runs are on disk
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (RecordFiles(dir).size() < 5 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep finished before it could be killed";
  const auto finished = RecordFiles(dir);
  ASSERT_GE(finished.size(), 5u);
  ASSERT_LT(finished.size(), 40u);

  const Result r = RunCli("sweep " + std::string(kResume) + " -o " + out + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("40 runs, " + std::to_string(finished.size()) + " resumed, " +
                          std::to_string(40 - finished.size()) + " run now"),
            std::string::npos)
      << r.output;
  // the finished runs were not recomputed
  const auto after = RecordFiles(dir);
  for (const auto& [name, time] : finished) {
    ASSERT_TRUE(after.count(name) == 1) << name;
    EXPECT_EQ(after.at(name), time) << name;
  }
  // every run id once, in order
  const std::vector<std::string> lines = Lines(dir / "results.csv");
  ASSERT_EQ(lines.size(), 41u);
  std::set<std::string> ids;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::string id = Cells(lines[i])[0];
    EXPECT_EQ(id, std::to_string(i - 1));
    ids.insert(id);
    EXPECT_EQ(Cells(lines[i])[3], "passed") << lines[i];
  }
  EXPECT_EQ(ids.size(), 40u);
  // and the table is that of an uninterrupted sweep
  const fs::path fresh = TempDir("resume_fresh");
  const Result f = RunCli("sweep " + std::string(kResume) + " -o " + fresh.string() + " -q");
  ASSERT_EQ(f.exit_code, 0) << f.output;
  EXPECT_EQ(ReadText(fresh / "results.csv"), ReadText(dir / "results.csv"));
}

TEST(LimitCliTest, BisectionOnAMonotoneConditionFindsTheThreshold) {
  const fs::path dir = TempDir("limit");
  // a synthetic condition on the varied key itself: fails above 300 kg
  const Result r = RunCli(
      "limit tests/integration/sweeps/short_straight.yaml --key vehicle.mass --range 200:400 "
      "--until \"vehicle.mass > 300 or status != passed\" --tolerance 5 -o " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // both ends, then ceil(log2(200 / 5)) = 6 halvings: 8 runs
  EXPECT_NE(r.output.find("limit: vehicle.mass = 300 passes, 303.125 fails (8 runs)"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("(8 runs)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("vehicle.mass = 400        fails"), std::string::npos) << r.output;
  std::ifstream in(dir / "limit.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["outcome"], "found");
  EXPECT_EQ(j["runs"].size(), 8u);
  EXPECT_LE(j["limit"].get<double>(), 300.0);
  EXPECT_GT(j["first_failure"].get<double>(), 300.0);
}

TEST(LimitCliTest, ALowerEndThatFailsIsExitThree) {
  const Result r = RunCli(
      "limit tests/integration/sweeps/short_straight.yaml --key vehicle.mass --range 310:400 "
      "--until \"vehicle.mass > 300\"");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("the lower end) already fails (2 runs)"), std::string::npos) << r.output;
}

TEST(LimitCliTest, BadConditionsAndKeysAreExitTwo) {
  const std::string base =
      "limit tests/integration/sweeps/short_straight.yaml --range 1:2 --key trajectory.speed_kmh ";
  Result r = RunCli(base + "--until \"cones > 0\"");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown field 'cones'"), std::string::npos) << r.output;
  r = RunCli(base + "--until \"termination > goal_reached\"");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("== or !="), std::string::npos) << r.output;
  r = RunCli("limit tests/integration/sweeps/short_straight.yaml --range 1:2 --key trajectory.sped "
             "--until \"status != passed\"");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("is not a key of the scenario"), std::string::npos) << r.output;
  r = RunCli(base + "--range 3:1 --until \"status != passed\"");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  // a status word no run has would fail every run
  r = RunCli(base + "--until \"status != pased\"");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("found 'pased', expected a status: one of passed, monitor_fault"),
            std::string::npos)
      << r.output;
}

// The shipped fault sweep (docs/closed_loop.md, "Fault injection"): 7 faults × 6 times into the
// ISO 3888-2 lane change, every run a row; each motor and sensor fault injected in the lane change
// (4–8 s) is caught within 0.5 s by its monitor and the robot stops (monitor_fault); a friction
// drop to 0.1 is caught only later, when the robot needs the friction.
TEST(SweepCliTest, TheShippedFaultSweepCatchesEachFaultWithinItsBound) {
  const fs::path dir = TempDir("faults");
  const Result r =
      RunCli("sweep scenarios/sweeps/iso3888_2_faults.yaml -o " + dir.string() + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<std::string> lines = Lines(dir / "results.csv");
  ASSERT_EQ(lines.size(), 43u) << r.output;
  const std::vector<std::string> header = Cells(lines[0]);
  const std::size_t faults = Column(header, "faults"), at = Column(header, "faults[0].at_s"),
                    status = Column(header, "status"),
                    monitor = Column(header, "fault_detection.first_monitor"),
                    latency = Column(header, "fault_detection.max_latency_s"),
                    speed = Column(header, "final_speed_mps");
  const std::map<std::string, std::string> expected = {
      {"steering_motor_blocked", "steering_response"},
      {"steering_motor_lost", "steering_torque_loss"},
      {"drive_motor_lost", "drive_torque_loss"},
      {"wheel_speed_sensor_frozen", "wheel_speed_stale"},
      {"steering_angle_sensor_frozen", "steering_response"},
      {"pose_dropout", "pose_timeout"}};
  int checked = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> c = Cells(lines[i]);
    ASSERT_EQ(c.size(), header.size()) << lines[i];
    SCOPED_TRACE(c[faults] + " at " + c[at]);
    const std::string type = c[faults].substr(c[faults].find("type: ") + 6,
                                              c[faults].find(',') - c[faults].find("type: ") - 6);
    if (type == "mu_drop") {
      // no monitor of its own (docs/closed_loop.md): seen late, by the thesis's monitors, or
      // not at all when the robot copes (it then ends short of its goal, fault_undetected); on
      // μ 0.1 the controlled stop takes longer than the run has left
      if (c[status] == "monitor_fault") {
        EXPECT_GT(std::stod(c[latency]), 0.5);
      } else {
        EXPECT_EQ(c[status], "fault_undetected");
      }
      continue;
    }
    EXPECT_EQ(c[status], "monitor_fault");
    EXPECT_LT(std::stod(c[speed]), 0.05);  // standing after the controlled stop
    ASSERT_TRUE(expected.count(type)) << type;
    EXPECT_EQ(c[monitor], expected.at(type));
    if (std::stod(c[at]) >= 4.0) {
      EXPECT_LE(std::stod(c[latency]), 0.5);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 6 * 5);
}

}  // namespace
