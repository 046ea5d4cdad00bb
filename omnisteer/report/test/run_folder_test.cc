#include "omnisteer/report/run_folder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/core/test/file_text.h"
#include "omnisteer/core/test/temp_dir.h"

namespace omnisteer::report {
namespace {

using test_support::WriteText;

namespace fs = std::filesystem;

fs::path Folder(const std::string& name) {
  return test_support::FreshTempDir("run_folder_test_" + name);
}

constexpr char kSummary[] = R"({"scenario": "study", "termination": "completed"})";
constexpr char kCsv[] = "t[s],x[m],fz_fl[N]\n0,0,700\n0.005,0.01,701.5\n0.01,0.02,702\n";

// the message of the InputError `f` throws (empty when it does not throw)
template <typename F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RunFolderTest, ReadsChannelsUnitsAndSummary) {
  const fs::path dir = Folder("good");
  WriteText(dir / "summary.json", kSummary);
  WriteText(dir / "timeseries.csv", kCsv);
  const RunFolder run = ReadRunFolder(dir);
  EXPECT_EQ(run.name, "study");
  EXPECT_EQ(run.kind, "open_loop");
  ASSERT_EQ(run.series.channels.size(), 3u);
  EXPECT_EQ(run.series.rows, 3u);
  EXPECT_EQ(run.series.channels[2].name, "fz_fl");
  EXPECT_EQ(run.series.channels[2].unit, "N");
  EXPECT_EQ(run.series.Find("fz_fl")->values[1], 701.5);
  EXPECT_EQ(run.series.Find("nothing"), nullptr);
  EXPECT_TRUE(run.description.is_null());
  EXPECT_FALSE(run.notes.empty());  // no run.json
}

TEST(RunFolderTest, MissingFilesAreNamed) {
  const fs::path dir = Folder("missing");
  EXPECT_NE(ErrorOf([&] { (void)ReadRunFolder(dir); }).find("summary.json: missing"),
            std::string::npos);
  WriteText(dir / "summary.json", kSummary);
  const std::string e = ErrorOf([&] { (void)ReadRunFolder(dir); });
  EXPECT_NE(e.find("timeseries.csv: missing"), std::string::npos) << e;
  EXPECT_NE(ErrorOf([&] { (void)ReadRunFolder(dir / "nope"); }).find("run folder not found"),
            std::string::npos);
}

TEST(RunFolderTest, BadSummaryIsNamed) {
  const fs::path dir = Folder("bad_summary");
  WriteText(dir / "summary.json", "{\"termination\": ");
  WriteText(dir / "timeseries.csv", kCsv);
  const std::string e = ErrorOf([&] { (void)ReadRunFolder(dir); });
  EXPECT_NE(e.find("summary.json"), std::string::npos) << e;
  EXPECT_NE(e.find("not valid JSON"), std::string::npos) << e;
  WriteText(dir / "summary.json", "{\"scenario\": \"x\"}");
  EXPECT_NE(ErrorOf([&] { (void)ReadRunFolder(dir); }).find("termination"), std::string::npos);
}

TEST(RunFolderTest, BadNumberNamesLineColumnAndChannel) {
  const std::string e =
      ErrorOf([] { (void)ParseTimeSeriesCsv("t[s],x[m],y[m]\n0,1,2\n0.1,1.5,abc\n", "ts.csv"); });
  EXPECT_NE(e.find("ts.csv:3:9"), std::string::npos) << e;
  EXPECT_NE(e.find("'y'"), std::string::npos) << e;
  EXPECT_NE(e.find("'abc' is not a number"), std::string::npos) << e;
}

TEST(RunFolderTest, MismatchedCellCountIsAnError) {
  const std::string e =
      ErrorOf([] { (void)ParseTimeSeriesCsv("t[s],x[m]\n0,1\n0.1,1,2\n", "ts.csv"); });
  EXPECT_NE(e.find("ts.csv:3:1"), std::string::npos) << e;
  EXPECT_NE(e.find("row has 3 cells, expected 2"), std::string::npos) << e;
}

TEST(RunFolderTest, NonFiniteIsAnErrorUnlessTheRunEndedOnIt) {
  const std::string text = "t[s],x[m]\n0,1\n0.1,nan\n0.2,3\n";
  const std::string e = ErrorOf([&] { (void)ParseTimeSeriesCsv(text, "ts.csv"); });
  EXPECT_NE(e.find("ts.csv:3:5"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a finite number"), std::string::npos) << e;
  std::size_t cut = 0;
  const TimeSeries ts = ParseTimeSeriesCsv(text, "ts.csv", true, &cut);
  EXPECT_EQ(ts.rows, 1u);
  EXPECT_EQ(cut, 3u);

  const fs::path dir = Folder("non_finite");
  WriteText(dir / "summary.json", R"({"termination": "non_finite_state"})");
  WriteText(dir / "timeseries.csv", text);
  const RunFolder run = ReadRunFolder(dir);
  EXPECT_EQ(run.series.rows, 1u);
  ASSERT_FALSE(run.notes.empty());
  EXPECT_NE(run.notes.front().find("line 3"), std::string::npos);
}

TEST(RunFolderTest, HeaderAndTimeAreChecked) {
  EXPECT_NE(ErrorOf([] { (void)ParseTimeSeriesCsv("", "ts.csv"); }).find("empty file"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] {
              (void)ParseTimeSeriesCsv("x[m],t[s]\n1,0\n", "ts.csv");
            }).find("expected the time `t[s]`"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { (void)ParseTimeSeriesCsv("t[s],x[m]\n", "ts.csv"); }).find("no data rows"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] {
              (void)ParseTimeSeriesCsv("t[s],x[m]\n0,1\n0,2\n", "ts.csv");
            }).find("does not increase"),
            std::string::npos);
  EXPECT_NE(
      ErrorOf([] { (void)ParseTimeSeriesCsv("t[s],x[m\n0,1\n", "ts.csv"); }).find("ts.csv:1:6"),
      std::string::npos);
  // CRLF line ends and a trailing empty line are fine
  EXPECT_EQ(ParseTimeSeriesCsv("t[s],x[m]\r\n0,1\r\n0.1,2\r\n\r\n", "ts.csv").rows, 2u);
}

TEST(RunFolderTest, ReferenceAndDescriptionAreRead) {
  const fs::path dir = Folder("closed");
  WriteText(dir / "summary.json",
            R"({"scenario": "iso", "mode": "closed_loop", "termination": "goal_reached"})");
  WriteText(dir / "timeseries.csv", kCsv);
  WriteText(
      dir / "reference.csv",
      "x,y,s,beta,v,t,tx,ty,curvature,cx,cy,a,user_point\n"
      "0,0,0,0,1,0,1,0,0,0,0,0,1\n0.5,0,0.5,0,1,0.5,1,0,0,0,0,0,0\n1,0,1,0,1,1,1,0,0,0,0,0,1\n");
  WriteText(dir / "run.json",
            R"({"kind": "closed_loop", "vehicle": {"wheels": [{"name": "fl"}]}})");
  const RunFolder run = ReadRunFolder(dir);
  EXPECT_EQ(run.kind, "closed_loop");
  ASSERT_TRUE(run.reference.has_value());
  EXPECT_EQ(run.reference->x.size(), 3u);
  EXPECT_EQ(run.reference->user_point, (std::vector<char>{1, 0, 1}));
  EXPECT_EQ(run.reference->t[1], 0.5);
  EXPECT_EQ(run.description["vehicle"]["wheels"][0]["name"], "fl");
  EXPECT_TRUE(run.notes.empty());

  WriteText(dir / "reference.csv", "x,y,t,user_point\n0,0,0,1\n0.5,zz,0.5,0\n");
  const std::string e = ErrorOf([&] { (void)ReadRunFolder(dir); });
  EXPECT_NE(e.find("reference.csv:3:5"), std::string::npos) << e;
  WriteText(dir / "reference.csv", "x,y,t,user_point\n0,0,0,1\n");
  WriteText(dir / "run.json", R"({"vehicle": 3})");
  EXPECT_NE(ErrorOf([&] { (void)ReadRunFolder(dir); }).find("run.json"), std::string::npos);
}

TEST(RunFolderTest, AReferenceRunJsonDoesNotNameIsNotDrawn) {
  // what an earlier version left: an open-loop run written over a closed-loop one's folder,
  // whose reference.csv stayed
  const fs::path dir = Folder("stale_reference");
  WriteText(dir / "summary.json", kSummary);
  WriteText(dir / "timeseries.csv", kCsv);
  WriteText(dir / "run.json",
            R"({"kind": "open_loop", "scenario": "study", "reference_file": null,
                "vehicle": {"wheels": []}})");
  WriteText(dir / "reference.csv", "x,y,t,user_point\n5,5,0,1\n6,6,1,1\n");
  const RunFolder run = ReadRunFolder(dir);
  EXPECT_FALSE(run.reference.has_value());
  ASSERT_EQ(run.notes.size(), 1u);
  EXPECT_NE(run.notes[0].find("reference.csv is not shown: run.json says this run has no "
                              "reference"),
            std::string::npos)
      << run.notes[0];
  // named but missing: the folder is incomplete
  WriteText(dir / "run.json",
            R"({"kind": "closed_loop", "scenario": "study", "reference_file": "reference.csv",
                "vehicle": {"wheels": []}})");
  fs::remove(dir / "reference.csv");
  const std::string e = ErrorOf([&] { (void)ReadRunFolder(dir); });
  EXPECT_NE(e.find("reference.csv: missing: run.json names it as the run's reference"),
            std::string::npos)
      << e;
  WriteText(dir / "run.json",
            R"({"scenario": "study", "reference_file": "../x.csv", "vehicle": {"wheels": []}})");
  EXPECT_NE(ErrorOf([&] { (void)ReadRunFolder(dir); })
                .find("reference_file is \"../x.csv\", expected null or a file name"),
            std::string::npos);
}

constexpr char kProfile[] =
    "s,v,v_given,v_max,a,t,limit\n"
    "0,0,0,0,1.5,0,user_point\n"
    "0.5,1.2247,1,2.5,1.5,0.8165,motor\n"
    "1,1.6,1,1.6,0,1.1,lateral\n"
    "1.5,1.6,1,1.6,-2,1.4125,friction\n"
    "2,0,0,0,0,2.0375,user_point\n";

constexpr char kProfileRunJson[] =
    R"({"kind": "closed_loop", "scenario": "iso", "reference_file": null,
        "speed_profile_file": "speed_profile.csv", "vehicle": {"wheels": []}})";

fs::path ProfileFolder(const std::string& name) {
  const fs::path dir = Folder(name);
  WriteText(dir / "summary.json",
            R"({"scenario": "iso", "mode": "closed_loop", "termination": "goal_reached"})");
  WriteText(dir / "timeseries.csv", kCsv);
  WriteText(dir / "run.json", kProfileRunJson);
  return dir;
}

TEST(RunFolderTest, SpeedProfileIsReadWhenRunJsonNamesIt) {
  const fs::path dir = ProfileFolder("profile");
  WriteText(dir / "speed_profile.csv", kProfile);
  const RunFolder run = ReadRunFolder(dir);
  ASSERT_TRUE(run.speed_profile.has_value());
  const SpeedProfilePoints& p = *run.speed_profile;
  ASSERT_EQ(p.s.size(), 5u);
  EXPECT_EQ(p.s[1], 0.5);
  EXPECT_EQ(p.v[1], 1.2247);
  EXPECT_EQ(p.v_given[2], 1.0);
  EXPECT_EQ(p.v_max[1], 2.5);
  EXPECT_EQ(p.a[3], -2.0);
  EXPECT_EQ(p.t[4], 2.0375);
  const auto& names = SpeedProfilePoints::names();
  ASSERT_EQ(names.size(), 8u);
  std::vector<std::string> limits;
  for (int l : p.limit) limits.push_back(names.at(static_cast<std::size_t>(l)));
  EXPECT_EQ(limits,
            (std::vector<std::string>{"user_point", "motor", "lateral", "friction", "user_point"}));
  for (const std::string& note : run.notes) {
    EXPECT_EQ(note.find("speed_profile"), std::string::npos) << note;
  }
  // every limit name of the writer (SpeedLimitName) is read back
  std::string every = "s,v,v_given,v_max,a,t,limit\n";
  for (std::size_t k = 0; k < names.size(); ++k) {
    every += std::to_string(k) + ",1,1,1,0," + std::to_string(k) + "," + names[k] + "\n";
  }
  const SpeedProfilePoints all = ParseSpeedProfileCsv(every, "speed_profile.csv");
  for (std::size_t k = 0; k < names.size(); ++k) EXPECT_EQ(all.limit[k], static_cast<int>(k));
  EXPECT_EQ(names[1], "lateral");
  EXPECT_EQ(names[3], "steering_rate");
  EXPECT_EQ(names[6], "friction");
}

TEST(RunFolderTest, ABadSpeedProfileLineIsNamed) {
  const fs::path dir = ProfileFolder("bad_profile");
  // a limit that is not one of the names, on line 4
  std::string text = kProfile;
  text.replace(text.find("lateral"), 7, "sideways");
  WriteText(dir / "speed_profile.csv", text);
  std::string e = ErrorOf([&] { (void)ReadRunFolder(dir); });
  EXPECT_NE(e.find("speed_profile.csv:4:19: column 'limit': 'sideways', expected one of "
                   "user_point, lateral, top_speed, steering_rate, motor, brake, friction, "
                   "wheel_load"),
            std::string::npos)
      << e;
  // a number that does not parse, line 3 column 3 (v_given)
  text = kProfile;
  text.replace(text.find("0.5,1.2247,1,"), 13, "0.5,1.2247,x,");
  WriteText(dir / "speed_profile.csv", text);
  e = ErrorOf([&] { (void)ReadRunFolder(dir); });
  EXPECT_NE(e.find("speed_profile.csv:3:12: column 'v_given': 'x' is not a number"),
            std::string::npos)
      << e;
  // a short row, line 5
  text = kProfile;
  text.replace(text.find("1.5,1.6,1,1.6,-2,"), 17, "1.5,1.6,1,-2,");
  WriteText(dir / "speed_profile.csv", text);
  e = ErrorOf([&] { (void)ReadRunFolder(dir); });
  EXPECT_NE(e.find("speed_profile.csv:5:1: row has 6 cells, expected 7"), std::string::npos) << e;
  // s going back, line 4
  text = kProfile;
  text.replace(text.find("1,1.6,1,1.6,0,"), 14, "0.25,1.6,1,1.6,0,");
  WriteText(dir / "speed_profile.csv", text);
  e = ErrorOf([&] { (void)ReadRunFolder(dir); });
  EXPECT_NE(e.find("speed_profile.csv:4:1: s 0.250000 m decreases"), std::string::npos) << e;
  // a header without a column
  WriteText(dir / "speed_profile.csv", "s,v,v_given,a,t,limit\n0,0,0,0,0,user_point\n");
  e = ErrorOf([&] { (void)ReadRunFolder(dir); });
  EXPECT_NE(e.find("speed_profile.csv:1:1: header lacks 'v_max'"), std::string::npos) << e;
}

TEST(RunFolderTest, AMissingSpeedProfileIsANote) {
  const fs::path dir = ProfileFolder("missing_profile");
  const RunFolder run = ReadRunFolder(dir);
  EXPECT_FALSE(run.speed_profile.has_value());
  std::string notes;
  for (const std::string& note : run.notes) notes += note + "\n";
  EXPECT_NE(notes.find("no speed_profile.csv: run.json names it as the run's fastest speed "
                       "profile; the speed profile figure is not shown"),
            std::string::npos)
      << notes;
  // without the key the run drove the given speeds: a speed_profile.csv there is not read
  WriteText(dir / "speed_profile.csv", "not a profile");
  WriteText(dir / "run.json",
            R"({"kind": "closed_loop", "scenario": "iso", "reference_file": null,
                "vehicle": {"wheels": []}})");
  EXPECT_FALSE(ReadRunFolder(dir).speed_profile.has_value());
  WriteText(dir / "run.json",
            R"({"scenario": "iso", "speed_profile_file": "../p.csv", "vehicle": {"wheels": []}})");
  EXPECT_NE(ErrorOf([&] {
              (void)ReadRunFolder(dir);
            }).find("speed_profile_file is \"../p.csv\", expected null or a file name"),
            std::string::npos);
}

TEST(RunFolderTest, SummaryAndRunJsonOfTwoScenariosAreRefused) {
  const fs::path dir = Folder("two_runs");
  WriteText(dir / "summary.json", kSummary);  // scenario "study"
  WriteText(dir / "timeseries.csv", kCsv);
  WriteText(dir / "run.json", R"({"scenario": "iso", "vehicle": {"wheels": []}})");
  const std::string e = ErrorOf([&] { (void)ReadRunFolder(dir); });
  EXPECT_NE(e.find("run.json: describes the run of scenario 'iso', but summary.json is of "
                   "'study': files of two runs"),
            std::string::npos)
      << e;
}

}  // namespace
}  // namespace omnisteer::report
