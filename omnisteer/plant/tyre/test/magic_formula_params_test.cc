#include "omnisteer/plant/tyre/magic_formula_params.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "omnisteer/core/units.h"
#include "omnisteer/plant/tyre/magic_formula.h"

namespace omnisteer::plant {
namespace {

constexpr char kChronoFile[] = "tests/data/tir/mf_185_80R14.tir";
constexpr char kDefaultFile[] = "data/tyres/robot_10in.tir";

/// A small valid property file, kept as sections of lines so a test can break one thing.
struct TirText {
  std::vector<std::pair<std::string, std::vector<std::string>>> sections = {
      {"MODEL", {"FITTYP = 6", "TYRESIDE = 'LEFT'"}},
      {"DIMENSION", {"UNLOADED_RADIUS = 0.3", "WIDTH = 0.2"}},
      {"VERTICAL", {"FNOMIN = 4000", "VERTICAL_STIFFNESS = 2e5"}},
      {"SCALING_COEFFICIENTS", {"LMUX = 1", "LMUY = 1"}},
      {"LONGITUDINAL_COEFFICIENTS", {"PCX1 = 1.6", "PDX1 = 1.0", "PKX1 = 20"}},
      {"LATERAL_COEFFICIENTS", {"PCY1 = 1.3", "PDY1 = 0.9", "PKY1 = -15", "PKY2 = 1.5"}},
      {"ALIGNING_COEFFICIENTS", {"QBZ1 = 10", "QCZ1 = 1.1", "QDZ1 = 0.1"}},
  };

  /// Replaces the line starting with `key` in `section` (or removes it when `line` is empty).
  TirText& Set(const std::string& section, const std::string& key, const std::string& line) {
    for (auto& [name, lines] : sections) {
      if (name != section) continue;
      for (auto it = lines.begin(); it != lines.end(); ++it) {
        if (it->rfind(key + " ", 0) == 0) {
          if (line.empty()) {
            lines.erase(it);
          } else {
            *it = line;
          }
          return *this;
        }
      }
      lines.push_back(line);
    }
    return *this;
  }
  TirText& DropSection(const std::string& section) {
    std::erase_if(sections, [&](const auto& s) { return s.first == section; });
    return *this;
  }
  /// The text; `LineOf("PDX1")` gives the 1-based line of a key in it.
  [[nodiscard]] std::string Render() const {
    std::string out = "$ generated\n";
    for (const auto& [name, lines] : sections) {
      out += "[" + name + "]\n";
      for (const std::string& l : lines) out += l + "\n";
    }
    return out;
  }
  [[nodiscard]] int LineOf(const std::string& start) const {
    int line = 1;
    for (const auto& [name, lines] : sections) {
      ++line;
      if ("[" + name + "]" == start) return line;
      for (const std::string& l : lines) {
        ++line;
        if (l.rfind(start, 0) == 0) return line;
      }
    }
    return -1;
  }
};

std::vector<Problem> ProblemsOf(const TirText& text) {
  try {
    (void)ReadMagicFormulaParams(TirFile::FromString(text.Render(), "bad.tir"));
  } catch (const InputError& e) {
    return e.problems();
  }
  return {};
}

const Problem* FindProblem(const std::vector<Problem>& problems, const std::string& key_path) {
  for (const Problem& p : problems) {
    if (p.key_path == key_path) return &p;
  }
  return nullptr;
}

TEST(MagicFormulaParamsTest, ReadsTheSharedFile) {
  const MagicFormulaParams p = LoadMagicFormulaParams(kChronoFile);
  EXPECT_EQ(p.model.fittyp, 6);  // from PROPERTY_FILE_FORMAT = 'PAC2002'
  EXPECT_EQ(p.model.use_mode, 4);
  EXPECT_EQ(p.model.tyre_side, TyreSide::kLeft);
  EXPECT_EQ(p.model.vxlow, 1.0);
  EXPECT_EQ(p.model.longvl, 16.7);
  EXPECT_EQ(p.dimension.unloaded_radius, 0.376);
  EXPECT_EQ(p.vertical.fnomin, 3800.0);
  EXPECT_EQ(p.vertical.vertical_stiffness, 1.75e5);
  EXPECT_EQ(p.ranges.kpumax, 1.5);
  EXPECT_EQ(p.ranges.fzmax, 8550.0);
  EXPECT_EQ(p.scaling.lmux, 1.0);
  EXPECT_EQ(p.longitudinal.pdx3, 9.9376e-6);
  EXPECT_EQ(p.longitudinal.ptx3, 0.03631);
  EXPECT_EQ(p.lateral.pky1, -12.536);
  EXPECT_EQ(p.lateral.pky4, 2.0);  // not in a PAC2002 file: the PAC2002 value
  EXPECT_EQ(p.lateral.rvy5, 1.9);
  EXPECT_TRUE(p.rolling.present);
  EXPECT_EQ(p.rolling.qsy1, 0.01);
  EXPECT_EQ(p.aligning.qbz10, 0.0);
  EXPECT_EQ(p.aligning.ssz4, -0.16022);
  EXPECT_EQ(p.aligning.mbelt, 3.5);
}

TEST(MagicFormulaParamsTest, ReadsTheShippedDefaultTyre) {
  const MagicFormulaParams p = LoadMagicFormulaParams(kDefaultFile);
  EXPECT_EQ(p.dimension.unloaded_radius, 0.215);
  EXPECT_NEAR(p.vertical.fnomin, 726.0, 50.0);
}

TEST(MagicFormulaParamsTest, MinimalFileIsValidWithDefaults) {
  const MagicFormulaParams p =
      ReadMagicFormulaParams(TirFile::FromString(TirText{}.Render(), "ok.tir"));
  EXPECT_EQ(p.longitudinal.pkx1, 20.0);
  EXPECT_EQ(p.longitudinal.rbx1, 0.0);
  EXPECT_EQ(p.scaling.lkx, 1.0);
  EXPECT_FALSE(p.rolling.present);
}

TEST(MagicFormulaParamsTest, AcceptsKnownFittyp) {
  for (const char* fittyp : {"6", "21", "61", "62"}) {
    const TirText text = TirText{}.Set("MODEL", "FITTYP", std::string("FITTYP = ") + fittyp);
    EXPECT_TRUE(ProblemsOf(text).empty()) << fittyp;
  }
}

TEST(MagicFormulaParamsTest, MissingSectionIsReportedOnce) {
  const std::vector<Problem> problems = ProblemsOf(TirText{}.DropSection("LATERAL_COEFFICIENTS"));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].file, "bad.tir");
  EXPECT_EQ(problems[0].key_path, "[LATERAL_COEFFICIENTS]");
  EXPECT_NE(problems[0].message.find("required section is missing"), std::string::npos);
}

TEST(MagicFormulaParamsTest, MissingKeyNamesSectionLineAndKey) {
  const TirText text = TirText{}.Set("LONGITUDINAL_COEFFICIENTS", "PKX1", "");
  const std::vector<Problem> problems = ProblemsOf(text);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].file, "bad.tir");
  EXPECT_EQ(problems[0].line, text.LineOf("[LONGITUDINAL_COEFFICIENTS]"));
  EXPECT_EQ(problems[0].key_path, "[LONGITUDINAL_COEFFICIENTS].PKX1");
  EXPECT_NE(problems[0].message.find("required key is missing"), std::string::npos);
}

TEST(MagicFormulaParamsTest, NonNumericValueNamesLineAndFoundText) {
  const TirText text = TirText{}.Set("LONGITUDINAL_COEFFICIENTS", "PDX1", "PDX1 = 1.o9");
  const std::vector<Problem> problems = ProblemsOf(text);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].line, text.LineOf("PDX1"));
  EXPECT_EQ(problems[0].key_path, "[LONGITUDINAL_COEFFICIENTS].PDX1");
  EXPECT_NE(problems[0].message.find("found `1.o9`, expected a number > 0"), std::string::npos);
}

TEST(MagicFormulaParamsTest, QuotedNumberIsNotANumber) {
  const TirText text = TirText{}.Set("VERTICAL", "FNOMIN", "FNOMIN = '4000'");
  const std::vector<Problem> problems = ProblemsOf(text);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].line, text.LineOf("FNOMIN"));
  EXPECT_NE(problems[0].message.find("found the quoted string '4000'"), std::string::npos);
}

TEST(MagicFormulaParamsTest, UnknownFittypIsAnError) {
  const TirText text = TirText{}.Set("MODEL", "FITTYP", "FITTYP = 5");
  const std::vector<Problem> problems = ProblemsOf(text);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].line, text.LineOf("FITTYP"));
  EXPECT_EQ(problems[0].key_path, "[MODEL].FITTYP");
  EXPECT_NE(problems[0].message.find("unknown FITTYP `5`"), std::string::npos);
}

// A huge FITTYP or USE_MODE is compared before any conversion to int (which would be undefined
// behaviour), and a fractional USE_MODE is no mode.
TEST(MagicFormulaParamsTest, HugeOrFractionalModelCodesAreErrorsNotConversions) {
  for (const char* fittyp : {"1e60", "-1e300", "6.5", "2147483654"}) {
    const TirText text = TirText{}.Set("MODEL", "FITTYP", std::string("FITTYP = ") + fittyp);
    const std::vector<Problem> problems = ProblemsOf(text);
    ASSERT_EQ(problems.size(), 1u) << fittyp;
    EXPECT_EQ(problems[0].key_path, "[MODEL].FITTYP") << fittyp;
    EXPECT_NE(problems[0].message.find(std::string("unknown FITTYP `") + fittyp + "`"),
              std::string::npos)
        << problems[0].message;
  }
  for (const char* mode : {"1e308", "-1e308", "2.5", "5", "9", "15", "2147483652"}) {
    TirText text;
    text.sections[0].second.push_back(std::string("USE_MODE = ") + mode);
    const std::vector<Problem> problems = ProblemsOf(text);
    ASSERT_EQ(problems.size(), 1u) << mode;
    EXPECT_EQ(problems[0].key_path, "[MODEL].USE_MODE") << mode;
    EXPECT_EQ(problems[0].line, text.LineOf("USE_MODE")) << mode;
    EXPECT_NE(problems[0].message.find(std::string("found `") + mode +
                                       "`, expected an integer 0 to 4, or 10 to 14"),
              std::string::npos)
        << problems[0].message;
  }
  for (const char* mode : {"0", "4", "-4", "12", "-14"}) {
    TirText text;
    text.sections[0].second.push_back(std::string("USE_MODE = ") + mode);
    EXPECT_TRUE(ProblemsOf(text).empty()) << mode;
  }
}

TEST(MagicFormulaParamsTest, UnknownPropertyFileFormatIsAnError) {
  const TirText text = TirText{}
                           .Set("MODEL", "FITTYP", "")
                           .Set("MODEL", "PROPERTY_FILE_FORMAT", "PROPERTY_FILE_FORMAT = 'PAC89'");
  const std::vector<Problem> problems = ProblemsOf(text);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].key_path, "[MODEL].PROPERTY_FILE_FORMAT");
  EXPECT_NE(problems[0].message.find("PAC89"), std::string::npos);

  const std::vector<Problem> neither = ProblemsOf(TirText{}.Set("MODEL", "FITTYP", ""));
  ASSERT_EQ(neither.size(), 1u);
  EXPECT_EQ(neither[0].key_path, "[MODEL].FITTYP");
}

TEST(MagicFormulaParamsTest, NegativeStiffnessIsNonPhysical) {
  const TirText text = TirText{}.Set("VERTICAL", "VERTICAL_STIFFNESS", "VERTICAL_STIFFNESS = -2e5");
  const std::vector<Problem> problems = ProblemsOf(text);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].line, text.LineOf("VERTICAL_STIFFNESS"));
  EXPECT_EQ(problems[0].key_path, "[VERTICAL].VERTICAL_STIFFNESS");
  EXPECT_NE(problems[0].message.find("found -200000, expected a number > 0"), std::string::npos);
}

TEST(MagicFormulaParamsTest, PositiveCorneringStiffnessIsAnotherSignConvention) {
  const TirText text = TirText{}.Set("LATERAL_COEFFICIENTS", "PKY1", "PKY1 = 15");
  const std::vector<Problem> problems = ProblemsOf(text);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].key_path, "[LATERAL_COEFFICIENTS].PKY1");
  EXPECT_NE(problems[0].message.find("sign convention"), std::string::npos);
}

TEST(MagicFormulaParamsTest, ReportsEveryProblemAtOnce) {
  const TirText text = TirText{}
                           .DropSection("ALIGNING_COEFFICIENTS")
                           .Set("MODEL", "FITTYP", "FITTYP = 99")
                           .Set("LONGITUDINAL_COEFFICIENTS", "PKX1", "")
                           .Set("LATERAL_COEFFICIENTS", "PDY1", "PDY1 = high")
                           .Set("VERTICAL", "VERTICAL_STIFFNESS", "VERTICAL_STIFFNESS = -1")
                           .Set("DIMENSION", "WIDTH", "WIDTH = 0.2 $ fine")
                           .Set("DIMENSION", "RIM_RADIUS", "RIM_RADIUS = 0.4");
  const std::vector<Problem> problems = ProblemsOf(text);
  EXPECT_EQ(problems.size(), 6u);
  EXPECT_NE(FindProblem(problems, "[ALIGNING_COEFFICIENTS]"), nullptr);
  EXPECT_NE(FindProblem(problems, "[MODEL].FITTYP"), nullptr);
  EXPECT_NE(FindProblem(problems, "[LONGITUDINAL_COEFFICIENTS].PKX1"), nullptr);
  ASSERT_NE(FindProblem(problems, "[LATERAL_COEFFICIENTS].PDY1"), nullptr);
  EXPECT_EQ(FindProblem(problems, "[LATERAL_COEFFICIENTS].PDY1")->line, text.LineOf("PDY1"));
  EXPECT_NE(FindProblem(problems, "[VERTICAL].VERTICAL_STIFFNESS"), nullptr);
  EXPECT_NE(FindProblem(problems, "[DIMENSION].RIM_RADIUS"), nullptr);
  for (const Problem& p : problems) EXPECT_EQ(p.file, "bad.tir");
}

TEST(MagicFormulaParamsTest, ParserProblemsComeWithTheOthers) {
  TirText text = TirText{}.Set("LONGITUDINAL_COEFFICIENTS", "PCX1", "PCX1 1.6");
  const std::vector<Problem> problems = ProblemsOf(text);
  // the malformed line, and the key it failed to define
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0].line, text.LineOf("PCX1"));
  EXPECT_EQ(problems[1].key_path, "[LONGITUDINAL_COEFFICIENTS].PCX1");
}

// --- [UNITS] ---------------------------------------------------------------------------

/// The powers of length, force, angle, mass and time of each dimensional key of the shared
/// file, written here from the Magic Formula equations (magic_formula.h), not taken from the
/// reader: a shift of α is an angle, a factor of α or γ is per angle, of γ² per angle².
struct Powers {
  int length = 0;
  int force = 0;
  int angle = 0;
  int mass = 0;
  int time = 0;
};
const std::map<std::string, Powers>& FixtureDimensions() {
  static const std::map<std::string, Powers> dims = {
      {"VXLOW", {1, 0, 0, 0, -1}},
      {"LONGVL", {1, 0, 0, 0, -1}},
      {"UNLOADED_RADIUS", {1}},
      {"WIDTH", {1}},
      {"RIM_RADIUS", {1}},
      {"RIM_WIDTH", {1}},
      {"VERTICAL_STIFFNESS", {-1, 1}},
      {"VERTICAL_DAMPING", {-1, 1, 0, 0, 1}},
      {"FNOMIN", {0, 1}},
      {"FZMIN", {0, 1}},
      {"FZMAX", {0, 1}},
      {"ALPMIN", {0, 0, 1}},
      {"ALPMAX", {0, 0, 1}},
      {"CAMMIN", {0, 0, 1}},
      {"CAMMAX", {0, 0, 1}},
      {"PDX3", {0, 0, -2}},
      {"RBX1", {0, 0, -1}},
      {"RHX1", {0, 0, 1}},
      {"PDY3", {0, 0, -2}},
      {"PEY4", {0, 0, -1}},
      {"PKY1", {0, 0, -1}},
      {"PKY3", {0, 0, -1}},
      {"PHY1", {0, 0, 1}},
      {"PHY2", {0, 0, 1}},
      {"PVY3", {0, 0, -1}},
      {"PVY4", {0, 0, -1}},
      {"RBY2", {0, 0, -1}},
      {"RBY3", {0, 0, 1}},
      {"RVY3", {0, 0, -1}},
      {"RVY4", {0, 0, -1}},
      {"QBZ1", {0, 0, -1}},
      {"QBZ2", {0, 0, -1}},
      {"QBZ3", {0, 0, -1}},
      {"QBZ4", {0, 0, -1}},
      {"QBZ5", {0, 0, -1}},
      {"QBZ9", {0, 0, -1}},
      {"QDZ3", {0, 0, -1}},
      {"QDZ4", {0, 0, -2}},
      {"QDZ8", {0, 0, -1}},
      {"QDZ9", {0, 0, -1}},
      {"QEZ5", {0, 0, -1}},
      {"QHZ1", {0, 0, 1}},
      {"QHZ2", {0, 0, 1}},
      {"SSZ3", {0, 0, -1}},
      {"SSZ4", {0, 0, -1}},
      {"QTZ1", {1, 0, -1}},
      {"MBELT", {0, 0, 0, 1}},
  };
  return dims;
}

/// SI values of the units a converted copy is written in.
struct Units {
  std::string length_name, force_name, angle_name, mass_name, time_name;
  double length, force, angle, mass, time;
};

/// The shared file written in `u`: its [UNITS] entries replaced, every dimensional key divided
/// by the SI value of its unit (printed to 17 digits).
std::string ConvertedFixture(const Units& u) {
  std::ifstream in(kChronoFile);
  std::stringstream out;
  const auto power = [](double base, int n) {
    double r = 1.0;
    for (int i = 0; i < n; ++i) r *= base;
    for (int i = 0; i > n; --i) r /= base;
    return r;
  };
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::size_t eq = line.find('=');
    std::string key = line.substr(0, eq == std::string::npos ? 0 : eq);
    key.erase(key.find_last_not_of(' ') + 1);
    const std::map<std::string, std::string> unit_lines = {{"LENGTH", u.length_name},
                                                           {"FORCE", u.force_name},
                                                           {"ANGLE", u.angle_name},
                                                           {"MASS", u.mass_name},
                                                           {"TIME", u.time_name}};
    if (unit_lines.count(key) != 0) {
      out << key << " = '" << unit_lines.at(key) << "'\n";
      continue;
    }
    const auto dim = FixtureDimensions().find(key);
    if (eq == std::string::npos || dim == FixtureDimensions().end()) {
      out << line << "\n";
      continue;
    }
    const Powers& d = dim->second;
    const double scale = power(u.length, d.length) * power(u.force, d.force) *
                         power(u.angle, d.angle) * power(u.mass, d.mass) * power(u.time, d.time);
    const std::string rest = line.substr(eq + 1);
    const std::size_t comment = rest.find('$');
    const double si = std::stod(rest.substr(0, comment));
    char value[64];
    std::snprintf(value, sizeof value, "%.17g", si / scale);
    out << key << " = " << value << (comment == std::string::npos ? "" : " " + rest.substr(comment))
        << "\n";
  }
  return out.str();
}

/// Fx, Fy, Mz and My of two parameter sets over loads, slips and cambers agree within 1e-12
/// relative (a 1 N floor for values near zero).
void ExpectSameForces(const MagicFormulaParams& a, const MagicFormulaParams& b) {
  const TyreModel tyre_a(a);
  const TyreModel tyre_b(b);
  int compared = 0;
  for (const double fz : {400.0, 3800.0, 7600.0}) {
    for (const double kappa : {-0.4, -0.05, 0.0, 0.03, 0.25}) {
      for (const double alpha : {-0.3, -0.04, 0.0, 0.06, 0.25}) {
        for (const double gamma : {-0.05, 0.0, 0.04}) {
          MagicFormulaInput in;
          in.fz = fz;
          in.kappa = kappa;
          in.alpha = alpha;
          in.gamma = gamma;
          in.vx = 12.0;
          const MagicFormulaOutput x = EvaluateMagicFormula(tyre_a, in);
          const MagicFormulaOutput y = EvaluateMagicFormula(tyre_b, in);
          const auto tol = [](double v) { return 1e-12 * std::max(std::abs(v), 1.0); };
          EXPECT_NEAR(x.fx, y.fx, tol(y.fx)) << fz << " " << kappa << " " << alpha << " " << gamma;
          EXPECT_NEAR(x.fy, y.fy, tol(y.fy)) << fz << " " << kappa << " " << alpha << " " << gamma;
          EXPECT_NEAR(x.mz, y.mz, tol(y.mz)) << fz << " " << kappa << " " << alpha << " " << gamma;
          EXPECT_NEAR(x.my, y.my, tol(y.my)) << fz << " " << kappa << " " << alpha << " " << gamma;
          ++compared;
        }
      }
    }
  }
  EXPECT_EQ(compared, 225);
}

// the case: the shared file written in mm, kN and degrees reads back to the same
// tyre, R0 0.376 m from `376`, the same forces within 1e-12
TEST(TirUnitsTest, AFileInMillimetresKilonewtonsAndDegreesGivesTheSameForces) {
  const MagicFormulaParams si = LoadMagicFormulaParams(kChronoFile);
  const std::string text =
      ConvertedFixture({"mm", "kN", "degree", "kg", "second", 1e-3, 1e3, kPi / 180.0, 1.0, 1.0});
  ASSERT_NE(text.find("LENGTH = 'mm'"), std::string::npos) << text;
  const MagicFormulaParams mm = ReadMagicFormulaParams(TirFile::FromString(text, "mm.tir"));
  EXPECT_NEAR(mm.dimension.unloaded_radius, 0.376, 1e-15);
  EXPECT_NEAR(mm.vertical.fnomin, 3800.0, 1e-12);
  EXPECT_NEAR(mm.vertical.vertical_stiffness, 1.75e5, 1e-9);
  EXPECT_NEAR(mm.vertical.vertical_damping, 50.0, 1e-12);
  EXPECT_NEAR(mm.ranges.cammax, 0.26181, 1e-15);
  EXPECT_NEAR(mm.lateral.pky1, -12.536, 1e-13);
  EXPECT_NEAR(mm.lateral.phy1, 0.0024749, 1e-17);
  ExpectSameForces(mm, si);
}

// every quantity at once in imperial units and milliseconds (speeds, damping, belt mass)
TEST(TirUnitsTest, AFileInInchesPoundsAndMillisecondsGivesTheSameForces) {
  const MagicFormulaParams si = LoadMagicFormulaParams(kChronoFile);
  const std::string text =
      ConvertedFixture({"inch", "lbf", "deg", "pound_mass", "millisecond", 0.0254, 4.4482216152605,
                        kPi / 180.0, 0.45359237, 1e-3});
  const MagicFormulaParams imperial =
      ReadMagicFormulaParams(TirFile::FromString(text, "imperial.tir"));
  EXPECT_NEAR(imperial.model.longvl, 16.7, 1e-13);
  EXPECT_NEAR(imperial.vertical.vertical_damping, 50.0, 1e-12);
  EXPECT_NEAR(imperial.aligning.mbelt, 3.5, 1e-14);
  ExpectSameForces(imperial, si);
}

// an SI file is read without arithmetic: with or without its [UNITS] section, bit for bit
TEST(TirUnitsTest, AnSiFileKeepsTheFilesNumbersBitForBit) {
  std::ifstream in(kChronoFile);
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  const std::size_t units = text.find("[UNITS]");
  const std::size_t model = text.find("[MODEL]");
  ASSERT_NE(units, std::string::npos);
  text.replace(units, model - units, "");
  const MagicFormulaParams without = ReadMagicFormulaParams(TirFile::FromString(text, "t.tir"));
  const MagicFormulaParams with = LoadMagicFormulaParams(kChronoFile);
  EXPECT_EQ(with.lateral.pky1, -12.536);
  EXPECT_EQ(with.dimension.unloaded_radius, 0.376);
  EXPECT_EQ(without.lateral.pky1, with.lateral.pky1);
  MagicFormulaInput input;
  input.fz = 4200.0;
  input.kappa = 0.07;
  input.alpha = -0.09;
  input.gamma = 0.02;
  input.vx = 15.0;
  const MagicFormulaOutput a = EvaluateMagicFormula(TyreModel(without), input);
  const MagicFormulaOutput b = EvaluateMagicFormula(TyreModel(with), input);
  EXPECT_EQ(a.fx, b.fx);
  EXPECT_EQ(a.fy, b.fy);
  EXPECT_EQ(a.mz, b.mz);
}

TEST(TirUnitsTest, AMillimetreRadiusOf215IsAQuarterMetreWheel) {
  TirText text = TirText{}
                     .Set("DIMENSION", "UNLOADED_RADIUS", "UNLOADED_RADIUS = 215")
                     .Set("DIMENSION", "WIDTH", "WIDTH = 105")
                     .Set("VERTICAL", "VERTICAL_STIFFNESS", "VERTICAL_STIFFNESS = 200");
  text.sections.insert(text.sections.begin(), {"UNITS", {"LENGTH = 'mm'"}});
  const MagicFormulaParams p = ReadMagicFormulaParams(TirFile::FromString(text.Render(), "mm.tir"));
  EXPECT_NEAR(p.dimension.unloaded_radius, 0.215, 1e-16);
  EXPECT_NEAR(p.dimension.width, 0.105, 1e-16);
  EXPECT_NEAR(p.vertical.vertical_stiffness, 2e5, 1e-9);  // N/mm
  // 2e5 N/mm would be 2e8 N/m, stiffer than any tyre
  const std::vector<Problem> stiff =
      ProblemsOf(text.Set("VERTICAL", "VERTICAL_STIFFNESS", "VERTICAL_STIFFNESS = 2e5"));
  ASSERT_EQ(stiff.size(), 1u);
  EXPECT_NE(stiff[0].message.find("found 2e+08 N/m (`2e5` with [UNITS] LENGTH = 'mm', FORCE = "
                                  "'newton'), expected 1000 N/m to 1e+08 N/m"),
            std::string::npos)
      << stiff[0].message;
}

// the same number in a file in metres: a 215 m tyre is refused, naming line, key, the unit
// it was read in and the range
TEST(TirUnitsTest, ARadiusOf215MetresIsAnError) {
  TirText text = TirText{}.Set("DIMENSION", "UNLOADED_RADIUS", "UNLOADED_RADIUS = 215");
  text.sections.insert(text.sections.begin(), {"UNITS", {"LENGTH = 'meter'"}});
  const std::vector<Problem> problems = ProblemsOf(text);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].file, "bad.tir");
  EXPECT_EQ(problems[0].line, text.LineOf("UNLOADED_RADIUS"));
  EXPECT_EQ(problems[0].key_path, "[DIMENSION].UNLOADED_RADIUS");
  EXPECT_EQ(problems[0].message,
            "found 215 m (`215` with [UNITS] LENGTH = 'meter'), expected 0.02 m to 2.5 m (a 4 cm "
            "robot wheel to a mining-truck tyre)");
  // without a [UNITS] section it says SI was assumed
  const std::vector<Problem> bare =
      ProblemsOf(TirText{}.Set("DIMENSION", "UNLOADED_RADIUS", "UNLOADED_RADIUS = 215"));
  ASSERT_EQ(bare.size(), 1u);
  EXPECT_NE(bare[0].message.find("no [UNITS] section: SI, LENGTH = 'meter'"), std::string::npos)
      << bare[0].message;
}

TEST(TirUnitsTest, AbsurdLoadsStiffnessesWidthsPressuresAndRangesAreErrors) {
  struct Case {
    std::string section, key, line, expected;
  };
  const std::vector<Case> cases = {
      {"VERTICAL", "FNOMIN", "FNOMIN = 0.5", "expected 1 N to 1e+06 N"},
      {"VERTICAL", "FNOMIN", "FNOMIN = 4e6", "expected 1 N to 1e+06 N"},
      {"VERTICAL", "VERTICAL_STIFFNESS", "VERTICAL_STIFFNESS = 175",
       "found 175 N/m (`175` with no [UNITS] section: SI, LENGTH = 'meter', FORCE = 'newton'), "
       "expected 1000 N/m to 1e+08 N/m"},
      {"VERTICAL", "VERTICAL_DAMPING", "VERTICAL_DAMPING = 5e7", "expected 0 N s/m to 1e+06 N s/m"},
      {"DIMENSION", "WIDTH", "WIDTH = 185", "found 185 m"},
      {"DIMENSION", "ASPECT_RATIO", "ASPECT_RATIO = 80", "found 80, expected 0 to 1.5"},
      {"OPERATING_CONDITIONS", "INFLPRES", "INFLPRES = 2.2", "expected 10000 Pa to 5e+06 Pa"},
      {"SLIP_ANGLE_RANGE", "ALPMAX", "ALPMAX = 90", "found 90 rad"},
      {"MODEL", "LONGVL", "LONGVL = 16700", "expected 0.001 m/s to 150 m/s"},
  };
  for (const Case& c : cases) {
    TirText text;
    if (c.section == "OPERATING_CONDITIONS" || c.section == "SLIP_ANGLE_RANGE") {
      text.sections.push_back({c.section, {}});
    }
    text.Set(c.section, c.key, c.line);
    const std::vector<Problem> problems = ProblemsOf(text);
    ASSERT_EQ(problems.size(), 1u) << c.line;
    EXPECT_EQ(problems[0].line, text.LineOf(c.key)) << c.line;
    EXPECT_EQ(problems[0].key_path, "[" + c.section + "]." + c.key);
    EXPECT_NE(problems[0].message.find(c.expected), std::string::npos)
        << c.line << ": " << problems[0].message;
  }
}

TEST(TirUnitsTest, AnUnknownUnitIsAnErrorNamingTheUnitsItKnows) {
  TirText text;
  text.sections.insert(text.sections.begin(),
                       {"UNITS", {"LENGTH = 'furlong'", "FORCE = 'newton'", "TIME = 'fortnight'"}});
  const std::vector<Problem> problems = ProblemsOf(text);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0].file, "bad.tir");
  EXPECT_EQ(problems[0].line, text.LineOf("LENGTH"));
  EXPECT_EQ(problems[0].key_path, "[UNITS].LENGTH");
  EXPECT_NE(problems[0].message.find("unknown length unit 'furlong', expected one of 'meter', "),
            std::string::npos)
      << problems[0].message;
  EXPECT_NE(problems[0].message.find("'mm'"), std::string::npos);
  EXPECT_NE(problems[0].message.find("'inch'"), std::string::npos);
  EXPECT_EQ(problems[1].key_path, "[UNITS].TIME");
  EXPECT_NE(problems[1].message.find("'millisecond'"), std::string::npos);
}

TEST(TirUnitsTest, UnitNamesAreMatchedInAnyCaseWithOrWithoutQuotes) {
  EXPECT_EQ(TirUnitFactor("LENGTH", "MM"), 1e-3);
  EXPECT_EQ(TirUnitFactor("length", "Millimeter"), 1e-3);
  EXPECT_EQ(TirUnitFactor("LENGTH", "inch"), 0.0254);
  EXPECT_EQ(TirUnitFactor("LENGTH", "foot"), 0.3048);
  EXPECT_EQ(TirUnitFactor("FORCE", "kN"), 1e3);
  EXPECT_EQ(TirUnitFactor("FORCE", "pound_force"), 4.4482216152605);
  EXPECT_EQ(TirUnitFactor("ANGLE", "Degree"), kPi / 180.0);
  EXPECT_EQ(TirUnitFactor("ANGLE", "radians"), 1.0);
  EXPECT_EQ(TirUnitFactor("MASS", "gram"), 1e-3);
  EXPECT_EQ(TirUnitFactor("TIME", "sec"), 1.0);
  EXPECT_EQ(TirUnitFactor("TIME", "millisecond"), 1e-3);
  EXPECT_FALSE(TirUnitFactor("LENGTH", "furlong"));
  EXPECT_FALSE(TirUnitFactor("LENGTH", "kN"));
  EXPECT_FALSE(TirUnitFactor("PRESSURE", "Pa"));

  TirText text = TirText{}
                     .Set("DIMENSION", "UNLOADED_RADIUS", "UNLOADED_RADIUS = 30")
                     .Set("DIMENSION", "WIDTH", "WIDTH = 20")
                     .Set("VERTICAL", "FNOMIN", "FNOMIN = 4")
                     .Set("VERTICAL", "VERTICAL_STIFFNESS", "VERTICAL_STIFFNESS = 200");
  text.sections.insert(text.sections.begin(),
                       {"UNITS", {"LENGTH = \"CM\"", "FORCE = kN", "ANGLE = 'Degrees'"}});
  const MagicFormulaParams p = ReadMagicFormulaParams(TirFile::FromString(text.Render(), "c.tir"));
  EXPECT_NEAR(p.dimension.unloaded_radius, 0.3, 1e-16);
  EXPECT_NEAR(p.vertical.fnomin, 4000.0, 1e-12);
  EXPECT_NEAR(p.vertical.vertical_stiffness, 2e7, 1e-6);    // kN/cm
  EXPECT_NEAR(p.lateral.pky1, -15.0 * 180.0 / kPi, 1e-12);  // per degree → per radian
}

// --- unknown keys ----------------------------------------------------------------------

std::vector<Problem> WarningsOf(const std::string& text) {
  Diagnostics warnings;
  (void)ReadMagicFormulaParams(TirFile::FromString(text, "w.tir"), &warnings);
  return warnings.problems();
}

TEST(TirUnknownKeysTest, ATypoIsAWarningNamingTheNearestKeyAndTheValuesAreStillRead) {
  const TirText text = TirText{}
                           .Set("LONGITUDINAL_COEFFICIENTS", "PDXX3", "PDXX3 = 0.5")
                           .Set("LATERAL_COEFFICIENTS", "PKY22", "pky22 = 1.5");
  Diagnostics warnings;
  const MagicFormulaParams p =
      ReadMagicFormulaParams(TirFile::FromString(text.Render(), "typo.tir"), &warnings);
  EXPECT_EQ(p.longitudinal.pdx3, 0.0);  // the typo is not taken for PDX3
  EXPECT_EQ(p.longitudinal.pkx1, 20.0);
  ASSERT_EQ(warnings.size(), 2u) << warnings.ToString();
  const Problem& w = warnings.problems()[0];
  EXPECT_EQ(w.file, "typo.tir");
  EXPECT_EQ(w.line, text.LineOf("PDXX3"));
  EXPECT_EQ(w.key_path, "[LONGITUDINAL_COEFFICIENTS].PDXX3");
  EXPECT_EQ(w.message,
            "unknown key, ignored; the nearest known key of [LONGITUDINAL_COEFFICIENTS] is PDX3");
  EXPECT_EQ(warnings.problems()[1].key_path, "[LATERAL_COEFFICIENTS].pky22");
  EXPECT_NE(warnings.problems()[1].message.find("is PKY2"), std::string::npos);
  // without a place for warnings the file reads the same
  EXPECT_EQ(
      ReadMagicFormulaParams(TirFile::FromString(text.Render(), "typo.tir")).longitudinal.pkx1,
      20.0);
}

TEST(TirUnknownKeysTest, AKeyInTheWrongSectionAndAnUnknownSectionAreNamed) {
  const TirText text = TirText{}.Set("LATERAL_COEFFICIENTS", "PDX3", "PDX3 = 0.1");
  TirText with_section = text;
  with_section.sections.push_back({"ALIGNING_COEFICIENTS", {"QBZ1 = 3"}});
  const std::vector<Problem> w = WarningsOf(with_section.Render());
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].key_path, "[LATERAL_COEFFICIENTS].PDX3");
  EXPECT_EQ(w[0].message,
            "unknown key in this section, ignored; PDX3 is a key of [LONGITUDINAL_COEFFICIENTS]");
  EXPECT_EQ(w[1].key_path, "[ALIGNING_COEFICIENTS]");
  EXPECT_EQ(w[1].line, with_section.LineOf("[ALIGNING_COEFICIENTS]"));
  EXPECT_EQ(w[1].message,
            "unknown section, its keys are ignored; the nearest known section is "
            "[ALIGNING_COEFFICIENTS]");
}

// the shipped files, and the keys and free-form sections of an Adams MF 6.2 file that this
// model does not use, give no warning
TEST(TirUnknownKeysTest, KnownButUnusedKeysAndFreeSectionsAreSilent) {
  for (const char* file : {kChronoFile, kDefaultFile}) {
    Diagnostics warnings;
    (void)LoadMagicFormulaParams(file, &warnings);
    EXPECT_TRUE(warnings.empty()) << file << ": " << warnings.ToString();
  }
  TirText text = TirText{}
                     .Set("MODEL", "USER_SUB_ID", "USER_SUB_ID = 815")
                     .Set("MODEL", "HMAX_LOCAL", "HMAX_LOCAL = 0.00025")
                     .Set("VERTICAL", "Q_RE0", "Q_RE0 = 0.9997")
                     .Set("VERTICAL", "BOTTOM_STIFF", "BOTTOM_STIFF = 2000000")
                     .Set("SCALING_COEFFICIENTS", "LMP", "LMP = 1");
  text.sections.insert(text.sections.begin(),
                       {"MDI_HEADER",
                        {"FILE_TYPE = 'tir'", "(COMMENTS)", "{comment_string}",
                         "'Tire - 205/60 R15'", "'Pressure = 2.2 bar'"}});
  text.sections.push_back({"ROLLING_COEFFICIENTS", {"QSY1 = 0.01", "QSY7 = 0.85", "QSY8 = -0.4"}});
  text.sections.push_back({"TURNSLIP_COEFFICIENTS", {"PDXP1 = 0.4", "QDRP1 = 1"}});
  text.sections.push_back({"INERTIA", {"MASS = 17.451", "IXX = 0.4"}});
  text.sections.push_back({"STRUCTURAL", {"LONGITUDINAL_STIFFNESS = 391219.8"}});
  text.sections.push_back({"SHAPE", {"{radial width}", "1.0 0.0", "0.9 1.0"}});
  EXPECT_TRUE(ProblemsOf(text).empty());
  const std::vector<Problem> w = WarningsOf(text.Render());
  EXPECT_TRUE(w.empty()) << w.front().ToString();
}

}  // namespace
}  // namespace omnisteer::plant
