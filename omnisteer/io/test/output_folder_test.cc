#include "omnisteer/io/output_folder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/core/test/file_text.h"
#include "omnisteer/core/test/temp_dir.h"

namespace omnisteer::io {
namespace {

namespace fs = std::filesystem;
using test_support::ReadText;
using test_support::WriteText;

// the names in `dir`, sorted
std::vector<std::string> Names(const fs::path& dir) {
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// an earlier closed-loop run's folder: its run.json marks it
void WriteEarlierRun(const fs::path& dir) {
  fs::create_directories(dir);
  WriteText(dir / "run.json", R"({"format": "omnisteer-run", "scenario": "old"})");
  WriteText(dir / "summary.json", R"({"omnisteer": "0.1.0", "termination": "goal_reached"})");
  WriteText(dir / "timeseries.csv", "t[s]\n0\n");
  WriteText(dir / "reference.csv", "x,y,t,user_point\n0,0,0,1\n");
}

std::string RefusalOf(const fs::path& target) {
  try {
    RunOutputFolder folder(target, "-o");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(OutputFolderTest, AnEarlierRunsFolderIsReplacedAsAWholeNeverMixed) {
  const fs::path base = test_support::FreshTempDir("output_folder_replace");
  const fs::path target = base / "run";
  WriteEarlierRun(target);
  {
    RunOutputFolder folder(target, "-o");
    // the files go to a hidden sibling, the earlier run stays whole until the commit
    EXPECT_EQ(folder.path().parent_path(), fs::weakly_canonical(base));
    EXPECT_EQ(folder.path().filename().string().rfind(".run.partial-", 0), 0u) << folder.path();
    WriteText(folder.path() / "run.json", R"({"format": "omnisteer-run", "scenario": "new"})");
    WriteText(folder.path() / "summary.json", "{}");
    EXPECT_EQ(Names(target).size(), 4u);
    folder.Commit();
  }
  // only the new run's files: the earlier reference.csv and timeseries.csv are gone
  EXPECT_EQ(Names(target), (std::vector<std::string>{"run.json", "summary.json"}));
  EXPECT_EQ(ReadText(target / "run.json"), R"({"format": "omnisteer-run", "scenario": "new"})");
  // no partial or old folder left next to it
  EXPECT_EQ(Names(base), (std::vector<std::string>{"run"}));
}

TEST(OutputFolderTest, ANewFolderIsCreatedWithItsParents) {
  const fs::path base = test_support::FreshTempDir("output_folder_new");
  const fs::path target = base / "a" / "b" / "run";
  RunOutputFolder folder(target, "-o");
  EXPECT_FALSE(fs::exists(target));  // not before the commit
  WriteText(folder.path() / "summary.json", "{}");
  folder.Commit();
  EXPECT_EQ(Names(target), (std::vector<std::string>{"summary.json"}));
  EXPECT_EQ(Names(base / "a" / "b"), (std::vector<std::string>{"run"}));
}

TEST(OutputFolderTest, AnEmptyFolderAndATrailingSlashAreFine) {
  const fs::path base = test_support::FreshTempDir("output_folder_empty");
  fs::create_directories(base / "run");
  RunOutputFolder folder(base.string() + "/run/", "-o");
  WriteText(folder.path() / "summary.json", "{}");
  folder.Commit();
  EXPECT_EQ(Names(base / "run"), (std::vector<std::string>{"summary.json"}));
  EXPECT_EQ(Names(base), (std::vector<std::string>{"run"}));
}

TEST(OutputFolderTest, AFolderOfOtherFilesIsRefusedNamingItAndLeftUntouched) {
  const fs::path base = test_support::FreshTempDir("output_folder_foreign");
  const fs::path home = base / "home";
  fs::create_directories(home / "src");
  WriteText(home / "notes.txt", "mine");
  const std::string message = RefusalOf(home);
  EXPECT_NE(message.find("-o: " + home.string() + " is not empty and not a run folder"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("'notes.txt', which omnisteer run does not write"), std::string::npos)
      << message;
  EXPECT_NE(message.find("nothing was changed"), std::string::npos) << message;
  EXPECT_EQ(Names(home), (std::vector<std::string>{"notes.txt", "src"}));
  EXPECT_EQ(ReadText(home / "notes.txt"), "mine");
  EXPECT_EQ(Names(base), (std::vector<std::string>{"home"}));  // no partial folder made

  // a run folder with a file of the user's in it: refused too (the user's file would go)
  const fs::path run = base / "run";
  WriteEarlierRun(run);
  WriteText(run / "plot.py", "");
  EXPECT_NE(RefusalOf(run).find("'plot.py'"), std::string::npos);
  EXPECT_TRUE(fs::exists(run / "plot.py"));
  // a folder inside (e.g. PNGs of a report) is not a run's either
  fs::remove(run / "plot.py");
  fs::create_directories(run / "png");
  EXPECT_NE(RefusalOf(run).find("'png'"), std::string::npos);
}

TEST(OutputFolderTest, RunFileNamesWithoutTheMarkOfARunAreRefused) {
  const fs::path base = test_support::FreshTempDir("output_folder_unmarked");
  const fs::path dir = base / "data";
  fs::create_directories(dir);
  WriteText(dir / "summary.json", R"({"mine": true})");
  const std::string message = RefusalOf(dir);
  EXPECT_NE(message.find("is not a run folder: neither its run.json nor its summary.json was "
                         "written by omnisteer run"),
            std::string::npos)
      << message;
  EXPECT_EQ(ReadText(dir / "summary.json"), R"({"mine": true})");
  // a summary.json of omnisteer run (from before run.json) marks it
  WriteText(dir / "summary.json", R"({"omnisteer": "0.1.0", "termination": "completed"})");
  EXPECT_EQ(RefusalOf(dir), "");
}

TEST(OutputFolderTest, AFileOrARootIsRefused) {
  const fs::path base = test_support::FreshTempDir("output_folder_file");
  WriteText(base / "file", "x");
  EXPECT_NE(RefusalOf(base / "file").find("exists and is not a folder"), std::string::npos);
  EXPECT_EQ(ReadText(base / "file"), "x");
  EXPECT_NE(RefusalOf("/").find("is the root folder"), std::string::npos);
}

TEST(OutputFolderTest, AParentThatIsAFileFailsWithoutDebris) {
  const fs::path base = test_support::FreshTempDir("output_folder_parent_file");
  WriteText(base / "file", "x");
  const std::string message = RefusalOf(base / "file" / "run");
  EXPECT_NE(message.find("cannot create the output directory " + (base / "file" / "run").string()),
            std::string::npos)
      << message;
  EXPECT_EQ(Names(base), (std::vector<std::string>{"file"}));
}

TEST(OutputFolderTest, AFolderNotCommittedIsRemovedAndTheEarlierRunKept) {
  const fs::path base = test_support::FreshTempDir("output_folder_failed");
  const fs::path target = base / "run";
  WriteEarlierRun(target);
  try {
    RunOutputFolder folder(target, "-o");
    WriteText(folder.path() / "timeseries.csv.tmp", "t[s]\n0.001\n");
    throw std::runtime_error("the run failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(Names(base), (std::vector<std::string>{"run"}));
  EXPECT_EQ(Names(target), (std::vector<std::string>{"reference.csv", "run.json", "summary.json",
                                                     "timeseries.csv"}));
  EXPECT_EQ(ReadText(target / "timeseries.csv"), "t[s]\n0\n");
}

TEST(OutputFolderTest, APartialFolderOfAGoneProcessIsRemovedOneOfALiveOneKept) {
  const fs::path base = test_support::FreshTempDir("output_folder_debris");
  const fs::path target = base / "run";
  std::string prefix;
  {
    RunOutputFolder probe(target, "-o");  // learns this host's prefix
    const std::string name = probe.path().filename().string();
    prefix = name.substr(0, name.size() - (std::to_string(::getpid()) + "-0").size());
  }
  // pid 2^22 + 1 is above Linux's largest (pid_max ≤ 2^22): no such process
  const fs::path gone = base / (prefix + "4194305-0");
  const fs::path live = base / (prefix + std::to_string(::getppid()) + "-0");
  fs::create_directories(gone);
  fs::create_directories(live);
  WriteText(gone / "timeseries.csv.tmp", "");
  RunOutputFolder folder(target, "-o");
  EXPECT_FALSE(fs::exists(gone));
  EXPECT_TRUE(fs::exists(live));
}

}  // namespace
}  // namespace omnisteer::io
