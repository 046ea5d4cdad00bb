#include "omnisteer/sweep/results_dir.h"

#include <gtest/gtest.h>

#include <fstream>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/core/test/file_text.h"
#include "omnisteer/core/test/temp_dir.h"

namespace omnisteer::sweep {
namespace {

using test_support::ReadText;

namespace fs = std::filesystem;

fs::path Fresh(const std::string& name) {
  return test_support::FreshTempDir("sweep_results_" + name, /*create=*/false);
}

TEST(ResultsDirTest, TableIsSortedByRunIdAndWrittenWithoutLeftovers) {
  const fs::path dir = Fresh("sorted");
  fs::create_directories(dir);
  std::map<long long, std::string> rows;
  rows[10] = "10,x";
  rows[2] = "2,y";
  rows[7] = "7,z";
  WriteResultsTable(dir, {"run_id", "v"}, rows);
  EXPECT_EQ(ReadText(dir / "results.csv"), "run_id,v\n2,y\n7,z\n10,x\n");
  EXPECT_FALSE(fs::exists(dir / "results.csv.tmp"));
  // rewriting replaces the file whole
  rows.erase(10);
  WriteResultsTable(dir, {"run_id", "v"}, rows);
  EXPECT_EQ(ReadText(dir / "results.csv"), "run_id,v\n2,y\n7,z\n");
}

TEST(ResultsDirTest, TheManifestNamesTheSweep) {
  const fs::path dir = Fresh("named");
  OpenResultsDir(dir, "abc", 4, {"run_id"}, "-o", "speed_mass", "sweeps/speed_mass.yaml");
  const nlohmann::json m = nlohmann::json::parse(ReadText(dir / "sweep.json"));
  EXPECT_EQ(m["name"], "speed_mass");
  EXPECT_EQ(m["sweep_file"], "sweeps/speed_mass.yaml");  // for the report's rerun commands
  EXPECT_EQ(m["run_count"], 4);
  // the name is not part of what a resume compares
  EXPECT_NO_THROW(OpenResultsDir(dir, "abc", 4, {"run_id"}, "-o", "renamed"));
}

TEST(ResultsDirTest, RecordsAreLoadedByIdAndLeftoversRemoved) {
  const fs::path dir = Fresh("records");
  OpenResultsDir(dir, "abc", 3000, {"run_id"}, "-o");
  EXPECT_FALSE(nlohmann::json::parse(ReadText(dir / "sweep.json")).contains("sweep_file"));
  WriteRunRecord(dir, {{"run_id", 1}, {"status", "passed"}});
  WriteRunRecord(dir, {{"run_id", 2500}, {"status", "bad_variant"}});
  EXPECT_EQ(RunRecordPath(dir, 2500), dir / "runs" / "0002" / "002500.json");
  // a run killed while its record was written, and a record cut short
  std::ofstream(RunRecordPath(dir, 3).string() + ".tmp") << "{\"run_id\": 3";
  std::ofstream(RunRecordPath(dir, 4)) << "{\"run_id\": 4";
  const std::map<long long, nlohmann::json> records = LoadRunRecords(dir, 3000);
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records.begin()->first, 1);
  EXPECT_EQ(records.rbegin()->second["status"], "bad_variant");
  EXPECT_FALSE(fs::exists(RunRecordPath(dir, 3).string() + ".tmp"));
}

TEST(ResultsDirTest, ADirectoryOfAnotherSweepIsRefused) {
  const fs::path dir = Fresh("refused");
  OpenResultsDir(dir, "abc", 10, {"run_id", "x"}, "-o");
  EXPECT_NO_THROW(OpenResultsDir(dir, "abc", 10, {"run_id", "x"}, "-o"));
  try {
    OpenResultsDir(dir, "abd", 10, {"run_id", "x"}, "-o");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("holds the results of another sweep"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(OpenResultsDir(dir, "abc", 11, {"run_id", "x"}, "-o"), InputError);
}

}  // namespace
}  // namespace omnisteer::sweep
