#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "apps/omnisteer/command.h"
#include "omnisteer/core/diagnostics.h"

namespace omnisteer::cli {
namespace {

namespace fs = std::filesystem;

class TrajectoryCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("omnisteer_traj_cmd_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }

  // runs `omnisteer trajectory args…` the way main does, InputError → 2
  static int Run(std::vector<std::string> args) {
    CLI::App app;
    CommandRunner runner = RegisterTrajectoryCommand(app);
    args.insert(args.begin(), "trajectory");
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    app.parse(reversed);
    try {
      return runner();
    } catch (const InputError&) {
      return kExitBadInput;
    } catch (const OutputError&) {
      return kExitCannotWrite;
    }
  }

  static std::string Read(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  fs::path dir_;
};

constexpr const char* kFeasible =
    "waypoints:\n  - {x: 0, y: 0, v: 2.0}\n  - {x: 10, y: 0, v: 2.0}\n";
// 5²/3 = 8.3 m/s² on the arc from user point 1 > 0.5 g
constexpr const char* kTightTurn =
    "start: {x: 0, y: 0, heading_deg: 0, v: 5}\n"
    "pieces:\n  - {line: 10, v: 5}\n  - {arc_deg: 90, radius: 3, v: 5}\n  - {line: 10, v: 5}\n";

TEST_F(TrajectoryCommandTest, FeasibleWritesTheCsvAndExitsZero) {
  const std::string in = Write("ok.yaml", kFeasible);
  const std::string csv = (dir_ / "ok.csv").string();
  EXPECT_EQ(Run({in, "--csv", csv}), kExitOk);
  std::istringstream text(Read(csv));
  std::string header;
  std::getline(text, header);
  EXPECT_EQ(header, "x,y,s,beta,v,t,tx,ty,curvature,cx,cy,a,user_point");
  std::string line;
  int rows = 0;
  int user = 0;
  while (std::getline(text, line)) {
    ++rows;
    if (line.back() == '1') ++user;
  }
  EXPECT_EQ(rows, 1005);  // 1001 rows on the path + 4 padding rows
  EXPECT_EQ(user, 2);
  EXPECT_FALSE(fs::exists(csv + ".tmp"));
}

TEST_F(TrajectoryCommandTest, LateralLimitExceededExitsThree) {
  const std::string in = Write("tight.yaml", kTightTurn);
  testing::internal::CaptureStdout();
  const int code = Run({in});
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_EQ(code, kExitLimitExceeded);
  EXPECT_NE(out.find("infeasible: waypoint 1 -> 2: lateral acceleration"), std::string::npos)
      << out;
  EXPECT_NE(out.find("4 user points"), std::string::npos) << out;
}

TEST_F(TrajectoryCommandTest, BadInputKeepsAnExistingCsv) {
  const std::string csv = Write("keep.csv", "old contents\n");
  const std::string in = Write("bad.yaml", "waypoints:\n  - {x: 0, y: 0, v: 1}\n");
  EXPECT_EQ(Run({in, "--csv", csv}), kExitBadInput);
  EXPECT_EQ(Read(csv), "old contents\n");
  EXPECT_FALSE(fs::exists(csv + ".tmp"));
}

TEST_F(TrajectoryCommandTest, AnUnwritableCsvIsAnOutputFailure) {
  const std::string in = Write("ok.yaml", kFeasible);
  EXPECT_EQ(Run({in, "--csv", (dir_ / "no_such_dir" / "out.csv").string()}), kExitCannotWrite);
}

TEST_F(TrajectoryCommandTest, GeneratorSectionWritesPathAndCones) {
  const std::string in =
      Write("iso.yaml", "trajectory: {generator: iso3888_2, vehicle_width: 1.1}\n");
  const std::string csv = (dir_ / "iso.csv").string();
  const std::string cones = (dir_ / "cones.csv").string();
  EXPECT_EQ(Run({in, "--csv", csv, "--cones", cones}), kExitOk);
  std::istringstream text(Read(cones));
  std::string line;
  std::getline(text, line);
  EXPECT_EQ(line, "x,y");
  std::getline(text, line);
  // lane 1 right line: −(1.1·1.1 + 0.25)/2
  EXPECT_EQ(line.substr(0, 2), "0,");
  EXPECT_NEAR(std::stod(line.substr(2)), -0.73, 1e-12);
  int rows = 1;
  while (std::getline(text, line)) ++rows;
  EXPECT_EQ(rows, 30);
  EXPECT_EQ(Read(csv).substr(0, 5), "x,y,s");
}

TEST_F(TrajectoryCommandTest, ConesNeedTheIsoGenerator) {
  const std::string in = Write("corner.yaml", "trajectory: {generator: corner}\n");
  EXPECT_EQ(Run({in}), kExitOk);
  const std::string cones = (dir_ / "cones.csv").string();
  EXPECT_EQ(Run({in, "--cones", cones}), kExitBadInput);
  EXPECT_FALSE(fs::exists(cones));
  const std::string plain = Write("ok.yaml", kFeasible);
  EXPECT_EQ(Run({plain, "--cones", cones}), kExitBadInput);
}

TEST_F(TrajectoryCommandTest, BadGeneratorIsBadInput) {
  const std::string in = Write("bad.yaml", "trajectory: {generator: corner, radius: -5}\n");
  EXPECT_EQ(Run({in}), kExitBadInput);
}

}  // namespace
}  // namespace omnisteer::cli
