#include "omnisteer/plant/tyre/magic_formula_params.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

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

}  // namespace
}  // namespace omnisteer::plant
