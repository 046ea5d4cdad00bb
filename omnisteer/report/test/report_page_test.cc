#include "omnisteer/report/report_page.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/core/test/temp_dir.h"
#include "omnisteer/files/atomic_file.h"

namespace omnisteer::report {
namespace {

namespace fs = std::filesystem;

RunFolder SmallRun(std::size_t rows) {
  RunFolder run;
  run.dir = "runs/small";
  run.name = "small</script>";
  run.kind = "closed_loop";
  run.summary = {{"termination", "goal_reached"}, {"cones_hit", 0}};
  TimeSeries& ts = run.series;
  ts.channels = {{"t", "s", {}},     {"x", "m", {}},          {"y", "m", {}},
                 {"yaw", "rad", {}}, {"delta_fl", "rad", {}}, {"fz_fl", "N", {}}};
  for (std::size_t i = 0; i < rows; ++i) {
    const double t = 0.001 * static_cast<double>(i);
    ts.channels[0].values.push_back(t);
    ts.channels[1].values.push_back(2.0 * t);
    ts.channels[2].values.push_back(-t);
    ts.channels[3].values.push_back(0.1);
    ts.channels[4].values.push_back(0.2);
    ts.channels[5].values.push_back(i == rows / 3 ? 0.0 : 700.0);  // a lift-off spike
  }
  ts.rows = rows;
  ReferencePoints ref;
  for (int i = 0; i < 5; ++i) {
    ref.x.push_back(i);
    ref.y.push_back(0.0);
    ref.t.push_back(i);
    ref.user_point.push_back(i == 0 || i == 4 ? 1 : 0);
  }
  run.reference = ref;
  return run;
}

ReportAssets FakeAssets() {
  ReportAssets a;
  a.html_template =
      "<title>{{TITLE}}</title><style>{{STYLE}}</style><script>{{PLOTLY}}</script>"
      "<script type=\"application/json\" id=\"omnisteer-data\">{{DATA}}</script>"
      "<script>{{SCRIPT}}</script>{{UNKNOWN}}";
  a.style = "body{}";
  a.plotly = "var plotly = '<!-- x -->';";
  a.script = "var page = 1; // {{DATA}} stays as it is";
  return a;
}

TEST(ReportPageTest, DataHoldsEveryChannelAtTheDecimatedLength) {
  ReportOptions o;
  o.max_points = 100;
  o.max_frames = 50;
  const nlohmann::json j = nlohmann::json::parse(ReportDataJson({SmallRun(1000)}, o));
  ASSERT_EQ(j["runs"].size(), 1u);
  const auto& run = j["runs"][0];
  EXPECT_EQ(run["rows"], 1000);
  const auto& series = run["series"];
  EXPECT_TRUE(series["thinned"].get<bool>());
  const std::size_t points = series["points"];
  EXPECT_EQ(points, 2u + 2u * 49u);
  EXPECT_EQ(series["t"].size(), points);
  ASSERT_EQ(series["channels"].size(), 5u);  // every channel but time
  for (const auto& c : series["channels"]) EXPECT_EQ(c["y"].size(), points) << c["name"];
  EXPECT_EQ(series["channels"][4]["name"], "fz_fl");
  EXPECT_EQ(series["channels"][4]["unit"], "N");
  // the one-sample lift-off survives the thinning
  double lowest = 1e9;
  for (const auto& v : series["channels"][4]["y"]) lowest = std::min(lowest, v.get<double>());
  EXPECT_EQ(lowest, 0.0);
  // frames: real rows at a stride, with the pose of those rows
  const auto& f = run["frames"];
  ASSERT_LE(f["row"].size(), 50u);
  EXPECT_EQ(f["row"].back(), 999);
  const std::size_t r = f["row"][7];
  EXPECT_NEAR(f["t"][7].get<double>(), 0.001 * static_cast<double>(r), 1e-12);
  EXPECT_NEAR(f["x"][7].get<double>(), 0.002 * static_cast<double>(r), 1e-9);
  EXPECT_EQ(f["delta"]["fl"].size(), f["row"].size());
  EXPECT_EQ(run["reference"]["user_point"], (nlohmann::json{1, 0, 0, 0, 1}));
  EXPECT_EQ(run["summary"]["cones_hit"], 0);
}

TEST(ReportPageTest, SpeedProfileIsStridedButKeepsEveryChangeOfLimit) {
  RunFolder run = SmallRun(10);
  EXPECT_TRUE(
      nlohmann::json::parse(ReportDataJson({run}, {}))["runs"][0]["speed_profile"].is_null());
  // 1001 points at 0.01 m, v_given 1 m/s; limits: user point, lateral from 1 to 503, one motor
  // point at 504, lateral to 999, user point at the goal
  SpeedProfilePoints p;
  for (int i = 0; i <= 1000; ++i) {
    p.s.push_back(0.01 * i);
    p.v.push_back(2.0);
    p.v_given.push_back(1.0);
    p.v_max.push_back(3.0);
    p.a.push_back(0.0);
    p.t.push_back(0.005 * i);
    p.limit.push_back(i == 0 || i == 1000 ? 0 : i == 504 ? 4 : 1);
  }
  run.speed_profile = p;
  ReportOptions o;
  o.max_points = 100;
  const auto j = nlohmann::json::parse(ReportDataJson({run}, o))["runs"][0]["speed_profile"];
  EXPECT_EQ(j["points"], 1001);
  EXPECT_EQ(j["limit_names"][4], "motor");
  const auto& s = j["s"];
  ASSERT_LE(s.size(), 100u + 6u);
  for (const char* key : {"v", "v_given", "v_max", "a", "t", "limit"}) {
    EXPECT_EQ(j[key].size(), s.size()) << key;
  }
  // every change of limit keeps both sides: 0|1, 503|504|505, 999|1000
  auto index_of = [&](double want) {
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (std::abs(s[i].get<double>() - want) < 1e-9) return static_cast<int>(i);
    }
    return -1;
  };
  for (const int grid : {0, 1, 503, 504, 505, 999, 1000}) {
    const int i = index_of(0.01 * grid);
    ASSERT_GE(i, 0) << "grid point " << grid << " kept";
    EXPECT_EQ(j["limit"][static_cast<std::size_t>(i)], grid == 0 || grid == 1000 ? 0
                                                       : grid == 504             ? 4
                                                                                 : 1);
  }
  // shares of the path: interval k..k+1 bound by point k's limit
  EXPECT_NEAR(j["limit_share"][0].get<double>(), 0.001, 1e-9);
  EXPECT_NEAR(j["limit_share"][4].get<double>(), 0.001, 1e-9);
  EXPECT_NEAR(j["limit_share"][1].get<double>(), 0.998, 1e-9);
  EXPECT_NEAR(j["length_m"].get<double>(), 10.0, 1e-9);
  EXPECT_NEAR(j["duration_s"].get<double>(), 5.0, 1e-9);
  EXPECT_NEAR(j["given_duration_s"].get<double>(), 10.0, 1e-6);  // 10 m at 1 m/s
}

TEST(ReportPageTest, ShortRunsAreNotThinned) {
  const nlohmann::json j = nlohmann::json::parse(ReportDataJson({SmallRun(300)}, {}));
  EXPECT_FALSE(j["runs"][0]["series"]["thinned"].get<bool>());
  EXPECT_EQ(j["runs"][0]["series"]["t"].size(), 300u);
  EXPECT_EQ(j["runs"][0]["frames"]["row"].size(), 300u);
}

TEST(ReportPageTest, PageInlinesEveryAssetAndTheDataSafely) {
  const std::string html = RenderReportHtml({SmallRun(10), SmallRun(20)}, FakeAssets(), {});
  EXPECT_NE(html.find("<style>body{}</style>"), std::string::npos);
  EXPECT_NE(html.find("var plotly = '<\\!-- x -->';"), std::string::npos);
  EXPECT_NE(html.find("// {{DATA}} stays as it is"), std::string::npos);
  EXPECT_NE(html.find("{{UNKNOWN}}"), std::string::npos);
  EXPECT_NE(html.find("<title>omnisteer report: small&lt;/script&gt; vs small&lt;/script&gt;"),
            std::string::npos);
  // the run name's "</script>" cannot end the data element early
  std::size_t closes = 0;
  for (std::size_t p = html.find("</script"); p != std::string::npos;
       p = html.find("</script", p + 1)) {
    ++closes;
  }
  EXPECT_EQ(closes, 3u);
  const std::size_t begin = html.find("id=\"omnisteer-data\">") + 20;
  const std::size_t end = html.find("</script>", begin);
  const nlohmann::json data = nlohmann::json::parse(html.substr(begin, end - begin));
  EXPECT_EQ(data["runs"].size(), 2u);
  EXPECT_EQ(data["runs"][1]["name"], "small</script>");
  EXPECT_EQ(data["runs"][1]["series"]["t"].size(), 20u);
}

TEST(ReportPageTest, WritingIsAtomicAndAFailedReportKeepsTheOldOne) {
  const fs::path dir = test_support::FreshTempDir("report_page");
  const fs::path out = dir / "report.html";
  WriteTextAtomically("old report", out);
  EXPECT_FALSE(fs::exists(dir / "report.html.tmp"));
  // a bad run folder: InputError, the old file stays, no temporary is left
  fs::create_directories(dir / "empty_run");
  EXPECT_THROW((void)WriteReport({dir / "empty_run"}, out), InputError);
  std::ifstream in(out);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "old report");
  EXPECT_FALSE(fs::exists(dir / "report.html.tmp"));
  // a folder that does not exist: a clear error, nothing written
  EXPECT_THROW(WriteTextAtomically("x", dir / "no" / "such" / "report.html"), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir / "no"));
}

}  // namespace
}  // namespace omnisteer::report
