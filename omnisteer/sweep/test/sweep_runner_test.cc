#include "omnisteer/sweep/sweep_runner.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "omnisteer/core/test/file_text.h"
#include "omnisteer/sweep/results_dir.h"
#include "omnisteer/sweep/test/test_support.h"

namespace omnisteer::sweep {
namespace {

using test_support::ReadText;

namespace fs = std::filesystem;

SweepSpec Spec(const fs::path& dir) {
  return ReadSweepYaml(R"(base: base.yaml
variations:
  - {key: vehicle.mass, values: [250, -1, 350]}
  - {key: initial.speed_kmh, values: [5, 10]}
)",
                       "sweep.yaml", dir);
}

TEST(SweepRunnerTest, ThreadsGiveTheTableOfOneThreadAndResumeSkipsFinishedRuns) {
  const fs::path dir = test::TempDirWithBase("runner");
  const SweepSpec spec = Spec(dir);
  SweepOptions options;
  options.progress = false;
  options.jobs = 1;
  const SweepStats one = RunSweep(spec, dir / "one", options);
  EXPECT_EQ(one.total, 6);
  EXPECT_EQ(one.ran, 6);
  EXPECT_EQ(one.by_status.at("passed"), 4);
  EXPECT_EQ(one.by_status.at("bad_variant"), 2);
  options.jobs = 3;
  const SweepStats three = RunSweep(spec, dir / "three", options);
  EXPECT_EQ(three.workers, 3);
  const std::string table = ReadText(dir / "one" / "results.csv");
  EXPECT_EQ(table, ReadText(dir / "three" / "results.csv"));
  // header and six rows, sorted by run id
  std::istringstream lines(table);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line.rfind("run_id,vehicle.mass,initial.speed_kmh,status,reason,seed,", 0), 0u) << line;
  for (int id = 0; id < 6; ++id) {
    ASSERT_TRUE(std::getline(lines, line));
    EXPECT_EQ(line.rfind(std::to_string(id) + ",", 0), 0u) << line;
  }
  // remove two records: the rerun does exactly those
  fs::remove(RunRecordPath(dir / "three", 1));
  fs::remove(RunRecordPath(dir / "three", 4));
  const SweepStats resumed = RunSweep(spec, dir / "three", options);
  EXPECT_EQ(resumed.skipped, 4);
  EXPECT_EQ(resumed.ran, 2);
  EXPECT_EQ(ReadText(dir / "three" / "results.csv"), table);
  // --retry bad_variant: the two bad rows are done again, the rest kept
  options.retry = {"bad_variant"};
  const SweepStats retried = RunSweep(spec, dir / "three", options);
  EXPECT_EQ(retried.skipped, 4);
  EXPECT_EQ(retried.ran, 2);
  EXPECT_EQ(retried.by_status.at("bad_variant"), 2);
  EXPECT_EQ(ReadText(dir / "three" / "results.csv"), table);
}

// A damaged record ({"run_id": 5, "status": 7}, or one without a field of its row) used to end the
// resume with a raw JSON type error, exit 1; it is run again like a record cut short, and the
// table comes out as the first run's.
TEST(SweepRunnerTest, ADamagedRecordIsRunAgainOnResume) {
  const fs::path dir = test::TempDirWithBase("damaged");
  const SweepSpec spec = Spec(dir);
  SweepOptions options;
  options.progress = false;
  options.jobs = 1;
  (void)RunSweep(spec, dir / "out", options);
  const std::string table = ReadText(dir / "out" / "results.csv");
  std::ofstream(RunRecordPath(dir / "out", 5)) << R"({"run_id": 5, "status": 7})";
  nlohmann::json other = nlohmann::json::parse(ReadText(RunRecordPath(dir / "out", 2)));
  other.erase("seed");
  std::ofstream(RunRecordPath(dir / "out", 2)) << other.dump();
  SweepStats resumed;
  ASSERT_NO_THROW(resumed = RunSweep(spec, dir / "out", options));
  EXPECT_EQ(resumed.skipped, 4);
  EXPECT_EQ(resumed.ran, 2);
  EXPECT_EQ(ReadText(dir / "out" / "results.csv"), table);
}

TEST(SweepRunnerTest, PlainProgressLinesSayDoneRateAndTimeLeft) {
  const fs::path dir = test::TempDirWithBase("progress");
  const fs::path log = dir / "progress.txt";
  std::FILE* f = std::fopen(log.c_str(), "w");
  ASSERT_NE(f, nullptr);
  {
    Progress p(f, false, 1e9, 10, 4);
    p.Update(0, 0, true);
    p.End(6, 1);
  }
  std::fclose(f);
  const std::string text = ReadText(log);
  EXPECT_NE(text.find("sweep: 4/10 runs (40.0%), 0.00 runs/s, -- left, 0 failed\n"), std::string::npos)
      << text;
  EXPECT_NE(text.find("sweep: 10/10 runs (100.0%), "), std::string::npos) << text;
  EXPECT_NE(text.find("0:00:00 left, 1 failed\n"), std::string::npos) << text;
}

TEST(SweepRunnerTest, DefaultJobsShareTheCoresBetweenLocalRanks) {
  EXPECT_EQ(DefaultJobs(3, 1), 3);
  EXPECT_GE(DefaultJobs(0, 1), 1);
  EXPECT_EQ(DefaultJobs(0, 100000), 1);
}

TEST(SweepStatsTest, LowCoreShareNamesItsCause) {
  SweepStats s;
  s.ran = 40;
  s.workers = 2;
  s.wall_s = 10.0;
  s.run_s = 19.5;  // the workers had a run 97.5 % of the time
  s.cpu_s = 19.0;
  EXPECT_NEAR(s.CpuShare(), 0.95, 1e-12);
  EXPECT_EQ(s.CoreShareCause(), "");
  // runs that had a core half of their time: something else took it
  s.cpu_s = 9.75;
  EXPECT_NEAR(s.CpuWhileRunning(), 0.5, 1e-12);
  EXPECT_NE(s.CoreShareCause().find("50 % of a core while running: other programs"),
            std::string::npos)
      << s.CoreShareCause();
  // an idle machine: the runs had their core, the workers waited for work
  s.run_s = 10.0;
  s.cpu_s = 9.9;
  EXPECT_NEAR(s.BusyShare(), 0.5, 1e-12);
  EXPECT_EQ(s.CoreShareCause().find("other programs"), std::string::npos) << s.CoreShareCause();
  EXPECT_NE(s.CoreShareCause().find("waited for work 50 % of the time"), std::string::npos)
      << s.CoreShareCause();
  // one run for two workers
  s.ran = 1;
  s.run_s = 5.0;
  s.cpu_s = 5.0;
  EXPECT_NE(s.CoreShareCause().find("1 run for 2 workers"), std::string::npos)
      << s.CoreShareCause();
}

}  // namespace
}  // namespace omnisteer::sweep
