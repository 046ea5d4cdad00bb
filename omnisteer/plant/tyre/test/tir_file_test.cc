#include "omnisteer/plant/tyre/tir_file.h"

#include <gtest/gtest.h>

#include <string>

namespace omnisteer::plant {
namespace {

constexpr char kChronoFile[] = "tests/data/tir/mf_185_80R14.tir";

TEST(TirFileTest, ReadsCommentsQuotesAndAnyCase) {
  const std::string text =
      "! a whole-line comment\n"
      "$---------------------------------------------- a dollar line\n"
      "[Model]\n"
      "  property_file_format = 'PAC2002'   $ trailing comment\n"
      "TyreSide = \"LEFT $ not a comment\"\n"
      "[vertical]   $ section with a comment\n"
      "FNOMIN=3800$no spaces\r\n"
      "\n"
      "Vertical_Stiffness =  1.75e+005\n";
  const TirFile tir = TirFile::FromString(text, "inline.tir");
  EXPECT_TRUE(tir.problems().empty()) << tir.problems().front().ToString();
  ASSERT_EQ(tir.sections().size(), 2u);

  const TirEntry* format = tir.Find("MODEL", "PROPERTY_FILE_FORMAT");
  ASSERT_NE(format, nullptr);
  EXPECT_EQ(format->value, "PAC2002");
  EXPECT_TRUE(format->quoted);
  EXPECT_EQ(format->line, 4);

  const TirEntry* side = tir.Find("model", "tyreside");
  ASSERT_NE(side, nullptr);
  EXPECT_EQ(side->value, "LEFT $ not a comment");

  const TirEntry* fnomin = tir.Find("VERTICAL", "fnomin");
  ASSERT_NE(fnomin, nullptr);
  EXPECT_EQ(fnomin->value, "3800");
  EXPECT_FALSE(fnomin->quoted);
  EXPECT_EQ(fnomin->line, 7);
  EXPECT_EQ(TirFile::ParseNumber(tir.Find("Vertical", "VERTICAL_STIFFNESS")->value), 175000.0);
  EXPECT_EQ(tir.Find("VERTICAL", "PROPERTY_FILE_FORMAT"), nullptr);
  EXPECT_EQ(tir.Find("NOSECTION", "FNOMIN"), nullptr);
}

TEST(TirFileTest, KeepsTableRows) {
  const TirFile tir = TirFile::FromString("[SHAPE]\n{radial width}\n 1.0 0.0\n 0.9 1.0\n", "t");
  EXPECT_TRUE(tir.problems().empty());
  ASSERT_NE(tir.FindSection("shape"), nullptr);
  EXPECT_EQ(tir.FindSection("shape")->table_rows.size(), 3u);
}

// the [MDI_HEADER] of an Adams file: a (COMMENTS) sub-block with a {comment_string} table of
// quoted lines, which hold `$` and `=` of their own
TEST(TirFileTest, KeepsSubBlocksAndQuotedTableRows) {
  const TirFile tir = TirFile::FromString(
      "[MDI_HEADER]\n"
      "FILE_TYPE = 'tir'\n"
      "(COMMENTS)\n"
      "{comment_string}\n"
      "'Tire - 205/60 R15 $ not a comment'\n"
      "'Pressure = 2.2 bar'\n",
      "header.tir");
  EXPECT_TRUE(tir.problems().empty()) << tir.problems().front().ToString();
  const TirSection* header = tir.FindSection("MDI_HEADER");
  ASSERT_NE(header, nullptr);
  ASSERT_EQ(header->entries.size(), 1u);
  ASSERT_EQ(header->table_rows.size(), 4u);
  EXPECT_EQ(header->table_rows[0], "(COMMENTS)");
  EXPECT_EQ(header->table_rows[2], "'Tire - 205/60 R15 $ not a comment'");
}

TEST(TirFileTest, ParsesNumbersAsPropertyFilesWriteThem) {
  EXPECT_EQ(TirFile::ParseNumber("1.75e+005"), 175000.0);
  EXPECT_EQ(TirFile::ParseNumber(" +3 "), 3.0);
  EXPECT_EQ(TirFile::ParseNumber("-.5"), -0.5);
  EXPECT_EQ(TirFile::ParseNumber("1.0D-3"), 1.0e-3);
  EXPECT_EQ(TirFile::ParseNumber("9.9376e-006"), 9.9376e-6);
  EXPECT_FALSE(TirFile::ParseNumber("abc"));
  EXPECT_FALSE(TirFile::ParseNumber("1.0 2.0"));
  EXPECT_FALSE(TirFile::ParseNumber("12x"));
  EXPECT_FALSE(TirFile::ParseNumber(""));
  EXPECT_FALSE(TirFile::ParseNumber("inf"));
  EXPECT_FALSE(TirFile::ParseNumber("nan"));
}

TEST(TirFileTest, ReportsEveryMalformedLineWithItsLine) {
  const std::string text =
      "KEY_BEFORE = 1\n"          // 1: outside any section
      "[MODEL\n"                  // 2: unterminated header
      "[MODEL]\n"                 // 3
      "this is not a key line\n"  // 4
      "A = 'unterminated\n"       // 5
      "B = 1\n"                   // 6
      "b = 2\n"                   // 7: duplicate of B
      "BAD KEY = 3\n";            // 8
  const TirFile tir = TirFile::FromString(text, "bad.tir");
  ASSERT_EQ(tir.problems().size(), 6u);
  const int expected_lines[] = {1, 2, 4, 5, 7, 8};
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(tir.problems()[i].file, "bad.tir");
    EXPECT_EQ(tir.problems()[i].line, expected_lines[i]) << tir.problems()[i].ToString();
  }
  EXPECT_NE(tir.problems()[4].message.find("duplicate key, first defined at line 6"),
            std::string::npos);
  EXPECT_EQ(tir.problems()[4].key_path, "[MODEL].b");
}

TEST(TirFileTest, ReadsTheSharedFile) {
  const TirFile tir = TirFile::FromFile(kChronoFile);
  EXPECT_TRUE(tir.problems().empty());
  const TirEntry* pky1 = tir.Find("LATERAL_COEFFICIENTS", "PKY1");
  ASSERT_NE(pky1, nullptr);
  EXPECT_EQ(pky1->line, 158);
  EXPECT_EQ(TirFile::ParseNumber(pky1->value), -12.536);
  EXPECT_EQ(tir.FindSection("LATERAL_COEFFICIENTS")->line, 149);
  EXPECT_EQ(tir.Find("MODEL", "PROPERTY_FILE_FORMAT")->value, "PAC2002");
}

TEST(TirFileTest, UnreadableFileThrowsNamingIt) {
  try {
    (void)TirFile::FromFile("no/such/file.tir");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(e.problems()[0].file, "no/such/file.tir");
  }
}

}  // namespace
}  // namespace omnisteer::plant
