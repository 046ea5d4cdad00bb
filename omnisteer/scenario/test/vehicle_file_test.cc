#include "omnisteer/scenario/vehicle_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "omnisteer/core/test/temp_dir.h"
#include "omnisteer/plant/tyre/test/mf61_text.h"
#include "omnisteer/scenario/data_dir.h"

namespace omnisteer {
namespace {

namespace fs = std::filesystem;

struct Read {
  plant::VehicleParams vehicle;
  plant::VehicleModel model;  ///< made of `vehicle` when there are no problems
  plant::RoadSpec road;
  std::vector<Problem> problems;
};

// reads `vehicle:` and `road:` of a YAML text, collecting the problems
Read ReadText(const std::string& text, const fs::path& base_dir = ".") {
  YamlReader r = YamlReader::FromString(text, "scenario.yaml");
  Read out;
  out.vehicle = ReadVehicleSection(r, r.root()["vehicle"], "vehicle", base_dir);
  out.road = ReadRoadSection(r, r.root()["road"], "road");
  out.problems = r.diagnostics().problems();
  if (out.problems.empty()) out.model = plant::VehicleModel(out.vehicle);
  return out;
}

bool HasProblem(const std::vector<Problem>& problems, const std::string& key,
                const std::string& text, int line = -1) {
  for (const Problem& p : problems) {
    if (p.key_path == key && p.message.find(text) != std::string::npos &&
        (line < 0 || p.line == line)) {
      return true;
    }
  }
  return false;
}

std::string Dump(const std::vector<Problem>& problems) {
  std::string s;
  for (const Problem& p : problems) s += p.ToString() + "\n";
  return s;
}

fs::path TempDir(const std::string& name) {
  return test_support::FreshTempDir("vehicle_file_test_" + name);
}

TEST(DataDirTest, FindsTheDefaultTyre) {
  const auto path = FindDataFile(kDefaultTyreFile);
  ASSERT_TRUE(path.has_value());
  EXPECT_TRUE(fs::is_regular_file(*path));
  EXPECT_FALSE(FindDataFile("tyres/no_such_tyre.tir").has_value());
}

TEST(VehicleFileTest, EmptySectionsGiveTheThesisRobotOnAFlatRoad) {
  const Read r = ReadText("name: x\n");
  ASSERT_TRUE(r.problems.empty()) << Dump(r.problems);
  EXPECT_DOUBLE_EQ(r.vehicle.mass, 296.09);
  EXPECT_DOUBLE_EQ(r.vehicle.cog_height, 0.2536);
  ASSERT_EQ(r.vehicle.wheels.size(), 4u);
  EXPECT_EQ(r.vehicle.wheels[0].name, "fl");
  EXPECT_DOUBLE_EQ(r.vehicle.tyre.dimension.unloaded_radius, 0.215);
  // the spec is valid and makes a model of its four wheels
  EXPECT_TRUE(plant::ValidateVehicleParams(r.vehicle).empty());
  EXPECT_EQ(r.model.wheel_count(), 4u);
  EXPECT_EQ(r.model.params().mass, r.vehicle.mass);
  EXPECT_FALSE(r.road.rough);
  EXPECT_DOUBLE_EQ(r.road.friction.mu, 1.0);
}

TEST(VehicleFileTest, KeysOverrideTheDefaultsAndTheDerivedValuesFollow) {
  const Read r = ReadText(
      "vehicle:\n"
      "  mass: 148.045\n"
      "  inertia: {ixx: 67.0, iyy: 154.5, izz: 151.3, ixz: 18.78}\n"
      "  motor: {peak_torque_nm: 25, gear_efficiency: 0.9, base_speed_kmh: 20, top_speed_kmh: 40}\n"
      "  brake: {max_torque_nm: 250}\n");
  ASSERT_TRUE(r.problems.empty()) << Dump(r.problems);
  EXPECT_DOUBLE_EQ(r.vehicle.mass, 148.045);
  EXPECT_DOUBLE_EQ(r.vehicle.inertia_B(0, 0), 67.0);
  EXPECT_DOUBLE_EQ(r.vehicle.inertia_B(0, 2), 18.78);
  EXPECT_DOUBLE_EQ(r.vehicle.inertia_B(2, 0), 18.78);
  EXPECT_DOUBLE_EQ(r.vehicle.inertia_B(0, 1), 0.0);
  EXPECT_DOUBLE_EQ(r.vehicle.motor.peak_torque, 25.0);
  EXPECT_DOUBLE_EQ(r.vehicle.motor.gear_efficiency, 0.9);
  EXPECT_DOUBLE_EQ(r.vehicle.brake.max_torque, 250.0);
  // km/h through the loaded radius R0 − (m·g/4)/Cz
  const double radius = 0.215 - 148.045 * 9.80665 / 4.0 / 1.0e5;
  EXPECT_NEAR(r.vehicle.motor.base_wheel_speed, (20.0 / 3.6) / radius, 1e-9);
  EXPECT_NEAR(r.vehicle.motor.max_wheel_speed, (40.0 / 3.6) / radius, 1e-9);
  // the static loads are those of the new mass: Σ Fz = m·g
  double sum = 0.0;
  for (std::size_t i = 0; i < 4; ++i) sum += r.model.derived().static_load[i];
  EXPECT_NEAR(sum, 148.045 * r.vehicle.gravity, 1e-6);
}

TEST(VehicleFileTest, ReadsAWheelList) {
  const Read r = ReadText(
      "vehicle:\n"
      "  wheels:\n"
      "    - {name: f, x: 0.6, y: 0.0, max_steer_deg: 90, min_steer_deg: -90}\n"
      "    - {name: rl, x: -0.4, y: 0.5}\n"
      "    - {name: rr, x: -0.4, y: -0.5, steer_inertia: 2.0}\n");
  ASSERT_TRUE(r.problems.empty()) << Dump(r.problems);
  ASSERT_EQ(r.vehicle.wheels.size(), 3u);
  EXPECT_EQ(r.vehicle.wheels[0].name, "f");
  EXPECT_NEAR(r.vehicle.wheels[0].max_steer_angle, kPi / 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.vehicle.wheels[2].steer_inertia, 2.0);
  EXPECT_TRUE(r.vehicle.wheels[2].mirror_tyre);  // right-hand side, left-hand tyre file
  EXPECT_FALSE(r.vehicle.wheels[1].mirror_tyre);
}

TEST(VehicleFileTest, ReadsARoughRoadWithFrictionZones) {
  const Read r = ReadText(
      "road:\n"
      "  type: iso8608\n"
      "  class: D\n"
      "  seed: 7\n"
      "  length: 200\n"
      "  max_wavenumber: 5\n"
      "  friction:\n"
      "    mu_left: 1.0\n"
      "    mu_right: 0.5\n"
      "    split_x_start: 10\n"
      "    patches: [{x_min: 20, x_max: 30, y_min: -2, y_max: 2, mu: 0.3}]\n");
  ASSERT_TRUE(r.problems.empty()) << Dump(r.problems);
  EXPECT_TRUE(r.road.rough);
  EXPECT_EQ(r.road.roughness.road_class, plant::RoadClass::kD);
  EXPECT_EQ(r.road.roughness.seed, 7u);
  EXPECT_DOUBLE_EQ(r.road.roughness.length, 200.0);
  EXPECT_DOUBLE_EQ(r.road.roughness.max_wavenumber, 5.0);
  EXPECT_TRUE(r.road.friction.split);
  EXPECT_DOUBLE_EQ(r.road.friction.mu_right, 0.5);
  EXPECT_DOUBLE_EQ(r.road.friction.split_x_start, 10.0);
  ASSERT_EQ(r.road.friction.patches.size(), 1u);
  EXPECT_DOUBLE_EQ(r.road.friction.patches[0].mu, 0.3);
}

TEST(VehicleFileTest, AMisspeltKeyNamesTheAllowedOnes) {
  const Read r = ReadText("vehicle:\n  mas: 200\n");
  ASSERT_EQ(r.problems.size(), 1u) << Dump(r.problems);
  EXPECT_EQ(r.problems[0].key_path, "vehicle.mas");
  EXPECT_EQ(r.problems[0].line, 2);
  EXPECT_NE(r.problems[0].message.find("expected one of: mass, cog_height"), std::string::npos);
}

TEST(VehicleFileTest, EveryProblemAtOnce) {
  const Read r = ReadText(
      "vehicle:\n"
      "  mass: -5\n"                                           // line 2
      "  inertia: {ixx: 1, iyy: 1, izz: 1, ixy: 5}\n"          // line 3: not PD
      "  motor: {gear_efficiency: 1.5, top_speed: 50}\n"       // line 4: range, unknown key
      "road:\n"
      "  type: iso8608\n"
      "  class: K\n"                                           // line 7
      "  track_correlation: 2\n");                             // line 8
  EXPECT_TRUE(HasProblem(r.problems, "vehicle.mass", "must be > 0", 2)) << Dump(r.problems);
  EXPECT_TRUE(HasProblem(r.problems, "vehicle.inertia", "positive definite", 3))
      << Dump(r.problems);
  EXPECT_TRUE(HasProblem(r.problems, "vehicle.motor.gear_efficiency", "must be <= 1", 4))
      << Dump(r.problems);
  EXPECT_TRUE(HasProblem(r.problems, "vehicle.motor.top_speed", "unknown key", 4))
      << Dump(r.problems);
  EXPECT_TRUE(HasProblem(r.problems, "road.class", "expected an ISO 8608 class", 7))
      << Dump(r.problems);
  EXPECT_TRUE(HasProblem(r.problems, "road.track_correlation", "must be <= 1", 8))
      << Dump(r.problems);
  EXPECT_EQ(r.problems.size(), 6u) << Dump(r.problems);
}

TEST(VehicleFileTest, WheelsNotAroundTheCogAreReportedAtTheWheels) {
  const Read r = ReadText(
      "vehicle:\n"
      "  wheels:\n"
      "    - {name: a, x: 1.0, y: 0.5}\n"
      "    - {name: b, x: 1.0, y: -0.5}\n"
      "    - {name: c, x: 2.0, y: 0.0}\n");
  EXPECT_TRUE(HasProblem(r.problems, "vehicle.wheels", "convex hull", 3)) << Dump(r.problems);
}

TEST(VehicleFileTest, AMissingTyreFileIsReportedAtItsKey) {
  const Read r = ReadText("vehicle:\n  mass: 200\n  tyre_file: nowhere.tir\n");
  ASSERT_EQ(r.problems.size(), 1u) << Dump(r.problems);
  EXPECT_EQ(r.problems[0].key_path, "vehicle.tyre_file");
  EXPECT_EQ(r.problems[0].line, 3);
  EXPECT_NE(r.problems[0].message.find("nowhere.tir"), std::string::npos);
}

TEST(VehicleFileTest, ABadTyreFileGivesItsProblemsWithTheScenarios) {
  const fs::path dir = TempDir("bad_tir");
  {
    std::ofstream out(dir / "bad.tir");
    out << "[MODEL]\nFITTYP = 99\n[DIMENSION]\nUNLOADED_RADIUS = abc\n";
  }
  const Read r = ReadText(
      "vehicle:\n  tyre_file: bad.tir\n  mass: 0\nroad:\n  class: Z\n  type: iso8608\n", dir);
  // the .tir problems name the .tir file and its lines; the scenario's its own
  bool tir_problem = false;
  for (const Problem& p : r.problems) tir_problem = tir_problem || p.file.find("bad.tir") != std::string::npos;
  EXPECT_TRUE(tir_problem) << Dump(r.problems);
  EXPECT_TRUE(HasProblem(r.problems, "vehicle.mass", "must be > 0", 3)) << Dump(r.problems);
  EXPECT_TRUE(HasProblem(r.problems, "road.class", "ISO 8608", 5)) << Dump(r.problems);
  EXPECT_GE(r.problems.size(), 4u) << Dump(r.problems);
}

TEST(VehicleFileTest, ABadTyreFileLeavesTheChecksThatDoNotNeedTheTyre) {
  const fs::path dir = TempDir("bad_tir_body");
  {
    std::ofstream out(dir / "bad.tir");
    out << "[MODEL]\nFITTYP = 99\n";
  }
  const Read r = ReadText(
      "vehicle:\n"
      "  tyre_file: bad.tir\n"
      "  inertia: {ixx: 1, iyy: 1, izz: 5}\n"  // line 3: with the default Ixz not definite
      "  wheels:\n"
      "    - {name: a, x: 1.0, y: 0.5}\n"
      "    - {name: b, x: 1.0, y: -0.5}\n"
      "    - {name: c, x: 2.0, y: 0.0}\n",
      dir);
  EXPECT_TRUE(HasProblem(r.problems, "vehicle.inertia", "positive definite", 3))
      << Dump(r.problems);
  EXPECT_TRUE(HasProblem(r.problems, "vehicle.wheels", "convex hull", 5)) << Dump(r.problems);
  // the tyre's own problems, and none about tyre data the file did not give
  bool tir_problem = false;
  for (const Problem& p : r.problems) {
    tir_problem = tir_problem || (p.file + p.message).find("bad.tir") != std::string::npos;
    EXPECT_EQ(p.key_path.find("vehicle.tyre."), std::string::npos) << Dump(r.problems);
  }
  EXPECT_TRUE(tir_problem) << Dump(r.problems);
}

TEST(VehicleFileTest, WithoutAVehicleSectionABadTyreGivesOnlyItsOwnProblems) {
  const fs::path dir = TempDir("bad_tir_default");
  {
    std::ofstream out(dir / "bad.tir");
    out << "[MODEL]\nFITTYP = 99\n";
  }
  const Read r = ReadText("vehicle:\n  tyre_file: bad.tir\n", dir);
  ASSERT_FALSE(r.problems.empty());
  for (const Problem& p : r.problems) {
    EXPECT_NE((p.file + p.message).find("bad.tir"), std::string::npos) << Dump(r.problems);
  }
}

// The inflation pressure acts on an MF 6.1 tyre with NOMPRES (here the shared PAC2002 file
// turned into one, PFZ1 = 0.6, NOMPRES 2 bar): 2.6 bar stiffen the tyre by 1 + 0.6·0.3. A
// PAC2002 tyre has no pressure terms, which is an error at the key.
TEST(VehicleFileTest, TyrePressureActsOnAnMf61TyreAndIsAnErrorForAPac2002One) {
  const fs::path dir = TempDir("pressure");
  {
    const std::string tir = test_support::Mf61Text(2e5, 2e5, {{"VERTICAL", "PFZ1 = 0.6\n"}});
    ASSERT_FALSE(tir.empty());
    std::ofstream(dir / "mf61.tir") << tir;
  }
  const Read nominal = ReadText("vehicle:\n  tyre_file: mf61.tir\n", dir);
  ASSERT_TRUE(nominal.problems.empty()) << Dump(nominal.problems);
  const Read pumped = ReadText("vehicle:\n  tyre_file: mf61.tir\n  tyre_pressure_bar: 2.6\n", dir);
  ASSERT_TRUE(pumped.problems.empty()) << Dump(pumped.problems);
  EXPECT_DOUBLE_EQ(pumped.vehicle.tyre.operating.inflation_pressure, 2.6e5);
  EXPECT_DOUBLE_EQ(pumped.model.derived().vertical_stiffness,
                   nominal.model.derived().vertical_stiffness * (1.0 + 0.6 * 0.3));
  // stiffer tyres deflect less under the same robot
  EXPECT_LT(pumped.model.derived().static_deflection[0],
            nominal.model.derived().static_deflection[0]);

  const Read pac = ReadText("vehicle:\n  mass: 250\n  tyre_pressure_bar: 2.2\n");
  ASSERT_EQ(pac.problems.size(), 1u) << Dump(pac.problems);
  EXPECT_TRUE(HasProblem(pac.problems, "vehicle.tyre_pressure_bar", "no pressure terms", 3))
      << Dump(pac.problems);
  const Read negative = ReadText("vehicle:\n  tyre_file: mf61.tir\n  tyre_pressure_bar: -1\n", dir);
  EXPECT_TRUE(HasProblem(negative.problems, "vehicle.tyre_pressure_bar", "must be > 0", 3))
      << Dump(negative.problems);
}

// length_m and max_wavenumber_per_m were length and max_wavenumber: both spellings read the same
TEST(VehicleFileTest, RoadKeysByTheirNewAndOlderNames) {
  const Read renamed = ReadText(
      "road: {type: iso8608, length_m: 200, sample_spacing_m: 0.05, min_wavenumber_per_m: 0.02, "
      "max_wavenumber_per_m: 5}\n");
  const Read older = ReadText(
      "road: {type: iso8608, length: 200, sample_spacing: 0.05, min_wavenumber: 0.02, "
      "max_wavenumber: 5}\n");
  ASSERT_TRUE(renamed.problems.empty()) << Dump(renamed.problems);
  ASSERT_TRUE(older.problems.empty()) << Dump(older.problems);
  EXPECT_EQ(renamed.road.roughness.length, 200.0);
  EXPECT_EQ(renamed.road.roughness.length, older.road.roughness.length);
  EXPECT_EQ(renamed.road.roughness.sample_spacing, older.road.roughness.sample_spacing);
  EXPECT_EQ(renamed.road.roughness.min_wavenumber, older.road.roughness.min_wavenumber);
  EXPECT_EQ(renamed.road.roughness.max_wavenumber, older.road.roughness.max_wavenumber);
  // both spellings, a typo, an old name on a flat road, and a value out of range under the old
  // name, named as written
  const Read bad = ReadText(
      "road:\n"
      "  length_m: 100\n"          // 2
      "  length: 200\n"            // 3
      "  sampel_spacing_m: 1\n"    // 4
      "  min_wavenumber: -1\n");   // 5
  EXPECT_TRUE(HasProblem(bad.problems, "road.length", "both spell the key length_m", 3))
      << Dump(bad.problems);
  EXPECT_TRUE(HasProblem(bad.problems, "road.sampel_spacing_m",
                         "did you mean 'sample_spacing_m'?", 4))
      << Dump(bad.problems);
  EXPECT_TRUE(HasProblem(bad.problems, "road.min_wavenumber", "must be > 0, found -1", 5))
      << Dump(bad.problems);
  EXPECT_TRUE(HasProblem(bad.problems, "road.length_m", "applies to type: iso8608 only", 2))
      << Dump(bad.problems);
}

TEST(VehicleFileTest, RoughnessKeysOnAFlatRoadAreErrors) {
  const Read r = ReadText("road:\n  class: C\n");
  ASSERT_EQ(r.problems.size(), 1u) << Dump(r.problems);
  EXPECT_EQ(r.problems[0].key_path, "road.class");
  EXPECT_NE(r.problems[0].message.find("iso8608 only"), std::string::npos);
}

TEST(VehicleFileTest, ValidationMessagesLandOnTheLineOfTheirKey) {
  YamlReader r = YamlReader::FromString("vehicle:\n  wheels:\n    - {name: a, x: 1, y: 2}\n",
                                        "s.yaml");
  AddValidationProblems(r, {"vehicle.wheels[0].y: found 2, expected less",
                            "road.roughness.length: found 0, expected > 0", "no key here"});
  const auto& p = r.diagnostics().problems();
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].key_path, "vehicle.wheels[0].y");
  EXPECT_EQ(p[0].line, 3);
  EXPECT_EQ(p[1].key_path, "road.length_m");  // the key's name (the file has no road)
  EXPECT_EQ(p[2].key_path, "");
  EXPECT_EQ(p[2].message, "no key here");
}

// A mass the tyres cannot carry is reported at `vehicle.mass`, the key the user wrote, with the
// static deflection it causes and the largest mass the tyre allows. By hand: m·g/4 =
// 35000·9.80665/4 = 85808 N on each tyre, ρ = 85808/1e5 N/m = 858.1 mm against R0/2 =
// 107.5 mm; the largest mass 0.1075·4·1e5/9.80665 = 4384.8 kg. (The robot's wheels share the load
// within 0.5 %: one mean.)
TEST(VehicleFileTest, AMassTheTyresCannotCarryIsReportedAtTheMass) {
  const Read r = ReadText("duration: 1\nvehicle:\n  mass: 35000\n");
  ASSERT_EQ(r.problems.size(), 1u) << Dump(r.problems);
  EXPECT_EQ(r.problems[0].ToString(),
            "scenario.yaml:3:9: vehicle.mass: 35000 kg puts 85.8 kN on each of the 4 tyres, a "
            "static deflection of 858.1 mm, more than the tyre allows; expected a mass below "
            "4384.8 kg (a deflection below R0/2 = 107.5 mm at VERTICAL_STIFFNESS 100 kN/m), or a "
            "stiffer tyre (vehicle.tyre_file, vehicle.tyre_pressure_bar)");
}

// A mass the tyres carry on average, on wheels that share it unevenly: the wheel near the CoG
// is named, the mass mentioned. Three wheels, a at x = 0.05 m, b and c at x = −1 m: the moment
// about the line bc gives a m·g·1/1.05 = 2000·9.80665/1.05 = 18679 N, ρ = 186.8 mm; the mean
// is m·g/3/kz = 65.4 mm.
TEST(VehicleFileTest, AWheelCarryingMoreThanItsTyreAllowsIsNamedWithTheMass) {
  const Read r = ReadText(
      "vehicle:\n"
      "  mass: 2000\n"
      "  wheels:\n"
      "    - {name: a, x: 0.05, y: 0}\n"
      "    - {name: b, x: -1, y: 0.5}\n"
      "    - {name: c, x: -1, y: -0.5}\n");
  ASSERT_EQ(r.problems.size(), 1u) << Dump(r.problems);
  EXPECT_EQ(r.problems[0].ToString(),
            "scenario.yaml:4:7: vehicle.wheels[0]: found 18.68 kN at rest on this wheel (a), a "
            "static deflection of 186.8 mm, more than the tyre allows; expected below R0/2 = "
            "107.5 mm at VERTICAL_STIFFNESS 100 kN/m: the CoG is too close to this wheel (at x "
            "0.05 m, y 0 m from the CoG), or vehicle.mass (2000 kg, 65.4 mm on each tyre when "
            "shared evenly) is too large for the tyre, or a stiffer tyre (vehicle.tyre_file, "
            "vehicle.tyre_pressure_bar)");
}

// A wheel the rigid-plane statics unload. Four wheels on a 1 m square whose centre is
// (−0.35, −0.35) m from the CoG: ρ_i = S·(1/4 + 0.35·(u_i + v_i)) with u, v = ±0.5 and
// S = m·g/kz, so the wheel at (−0.85, −0.85) carries −0.1·m·g = −290.4 N.
TEST(VehicleFileTest, AWheelTheStaticsUnloadIsNamedWithItsLoad) {
  const Read r = ReadText(
      "vehicle:\n"
      "  wheels:\n"
      "    - {name: fl, x: 0.15, y: 0.15}\n"
      "    - {name: fr, x: 0.15, y: -0.85}\n"
      "    - {name: rl, x: -0.85, y: 0.15}\n"
      "    - {name: rr, x: -0.85, y: -0.85}\n");
  ASSERT_EQ(r.problems.size(), 1u) << Dump(r.problems);
  EXPECT_EQ(r.problems[0].ToString(),
            "scenario.yaml:6:7: vehicle.wheels[3]: found -290.4 N at rest on this wheel (rr), at "
            "x -0.85 m, y -0.85 m from the CoG: it would lift off; expected every wheel loaded: "
            "the CoG is too close to the edge of the wheel base away from this wheel (x, y of "
            "every wheel are relative to the CoG)");
}

}  // namespace
}  // namespace omnisteer
