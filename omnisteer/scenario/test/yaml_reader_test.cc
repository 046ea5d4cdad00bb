#include "omnisteer/scenario/yaml_reader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>

#include "omnisteer/core/test/temp_dir.h"

namespace omnisteer {
namespace {

TEST(YamlReaderTest, ReadsNumbersAndReportsEveryProblemWithLine) {
  YamlReader r = YamlReader::FromString(
      "a: 1.5\n"
      "b: abc\n"
      "c: -2\n"
      "d: .inf\n"
      "typo: 3\n",
      "test.yaml");
  EXPECT_EQ(r.Number(r.root(), "a", "").value(), 1.5);
  EXPECT_FALSE(r.Number(r.root(), "b", "").has_value());
  EXPECT_FALSE(r.Number(r.root(), "c", "", {.min_exclusive = 0.0}).has_value());
  EXPECT_FALSE(r.Number(r.root(), "d", "").has_value());
  EXPECT_FALSE(r.RequiredNumber(r.root(), "e", "").has_value());
  r.CheckKeys(r.root(), "", {"a", "b", "c", "d"});
  const auto& p = r.diagnostics().problems();
  ASSERT_EQ(p.size(), 5u);
  EXPECT_EQ(p[0].ToString(), "test.yaml:2:4: b: expected a number, found 'abc'");
  EXPECT_EQ(p[1].ToString(), "test.yaml:3:4: c: must be > 0, found -2");
  EXPECT_EQ(p[2].ToString(), "test.yaml:4:4: d: expected a finite number, found .inf");
  EXPECT_EQ(p[3].key_path, "e");
  EXPECT_NE(p[3].message.find("missing"), std::string::npos);
  EXPECT_EQ(p[4].line, 5);
  EXPECT_NE(p[4].message.find("expected one of: a, b, c, d"), std::string::npos);
  EXPECT_THROW(r.diagnostics().ThrowIfAny(), InputError);
}

// YAML keeps the first of a repeated key and drops the others silently: each repeat is an
// error naming the first's line, at every level CheckKeys looks at.
TEST(YamlReaderTest, ARepeatedKeyIsAnErrorNamingTheFirst) {
  YamlReader r = YamlReader::FromString(
      "a: 1\n"
      "b: {x: 1, x: 2}\n"
      "a: 2\n"
      "a: 3\n",
      "dup.yaml");
  r.CheckKeys(r.root(), "", {"a", "b"});
  r.CheckKeys(r.root()["b"], "b", {"x"});
  const auto& p = r.diagnostics().problems();
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].ToString(),
            "dup.yaml:3:1: a: duplicate key (first at line 1), expected each key once");
  EXPECT_EQ(p[1].ToString(),
            "dup.yaml:4:1: a: duplicate key (first at line 1), expected each key once");
  EXPECT_EQ(p[2].ToString(),
            "dup.yaml:2:11: b.x: duplicate key (first at line 2), expected each key once");
}

TEST(YamlReaderTest, MalformedYamlNamesFileAndLine) {
  try {
    YamlReader::FromString("a: [1, 2\nb: 3\n", "bad.yaml");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(e.problems()[0].file, "bad.yaml");
    EXPECT_GT(e.problems()[0].line, 0);
    EXPECT_NE(std::string(e.what()).find("not valid YAML"), std::string::npos);
  }
}

TEST(YamlReaderTest, MissingFileIsAnInputError) {
  EXPECT_THROW(YamlReader::FromFile("does/not/exist.yaml"), InputError);
}

TEST(YamlReaderTest, StringChoicesAndIntegers) {
  YamlReader r = YamlReader::FromString("mode: crab\nn: 2.5\nm: 4\n", "t.yaml");
  EXPECT_FALSE(r.String(r.root(), "mode", "", {"car", "robot"}).has_value());
  EXPECT_FALSE(r.Integer(r.root(), "n", "", 0, 10).has_value());
  EXPECT_EQ(r.Integer(r.root(), "m", "", 0, 10).value(), 4);
  ASSERT_EQ(r.diagnostics().size(), 2u);
  EXPECT_NE(r.diagnostics().problems()[0].message.find("expected one of: car, robot"),
            std::string::npos);
}

// The problem FromString throws for `text`, as the user sees it; "" when it parses.
std::string FromStringError(const std::string& text) {
  try {
    (void)YamlReader::FromString(text, "in.yaml");
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().size(), 1u) << e.what();
    return e.what();
  }
  return "";
}

// UTF-16 of an ASCII text: each character and a NUL, low byte first (little-endian) or second
std::string Utf16(std::string_view ascii, bool little_endian) {
  std::string out;
  for (char c : ascii) out += little_endian ? std::string{c, '\0'} : std::string{'\0', c};
  return out;
}

// UTF-32 of an ASCII text: the character and three NULs
std::string Utf32(std::string_view ascii, bool little_endian) {
  std::string out;
  for (char c : ascii) {
    out += little_endian ? std::string{c, '\0', '\0', '\0'} : std::string{'\0', '\0', '\0', c};
  }
  return out;
}

// UTF-8 text, with or without its byte-order mark, reads; the characters of every length
// (2: ß, 3: €, 4: an emoji) are UTF-8.
TEST(YamlReaderTest, Utf8TextWithOrWithoutAByteOrderMarkIsRead) {
  const std::string text =
      "name: Stra\xC3\x9F"
      "e\nnote: 5 \xE2\x82\xAC \xF0\x9F\x9A\x97\n";
  EXPECT_EQ(CheckUtf8Text(text, "in.yaml"), std::nullopt);
  for (const std::string& t : {text, "\xEF\xBB\xBF" + text}) {
    const YamlReader r = YamlReader::FromString(t, "in.yaml");
    EXPECT_EQ(r.root()["name"].Scalar(),
              "Stra\xC3\x9F"
              "e");
    EXPECT_EQ(r.root()["note"].Scalar(), "5 \xE2\x82\xAC \xF0\x9F\x9A\x97");
  }
}

// UTF-16 and UTF-32 are named, by their byte-order mark or, without one, by the NULs of the
// ASCII characters' high bytes.
TEST(YamlReaderTest, Utf16AndUtf32TextIsNamedWithItsByteOrder) {
  const std::string yaml = "duration: 1\nvehicle:\n  mass: 300\n";
  const std::string tail = ", expected UTF-8 YAML (save it as UTF-8)";
  EXPECT_EQ(FromStringError("\xFF\xFE" + Utf16(yaml, true)),
            "in.yaml: is UTF-16 text (little-endian, by its byte-order mark)" + tail);
  EXPECT_EQ(FromStringError("\xFE\xFF" + Utf16(yaml, false)),
            "in.yaml: is UTF-16 text (big-endian, by its byte-order mark)" + tail);
  EXPECT_EQ(FromStringError(Utf16(yaml, true)), "in.yaml: is UTF-16 text (little-endian)" + tail);
  EXPECT_EQ(FromStringError(Utf16(yaml, false)), "in.yaml: is UTF-16 text (big-endian)" + tail);
  EXPECT_EQ(FromStringError(std::string("\xFF\xFE\0\0", 4) + Utf32(yaml, true)),
            "in.yaml: is UTF-32 text (little-endian, by its byte-order mark)" + tail);
  EXPECT_EQ(FromStringError(std::string("\0\0\xFE\xFF", 4) + Utf32(yaml, false)),
            "in.yaml: is UTF-32 text (big-endian, by its byte-order mark)" + tail);
  EXPECT_EQ(FromStringError(Utf32(yaml, true)), "in.yaml: is UTF-32 text (little-endian)" + tail);
  EXPECT_EQ(FromStringError(Utf32(yaml, false)), "in.yaml: is UTF-32 text (big-endian)" + tail);
}

// A NUL byte or a control character other than tab, line feed and carriage return: a binary
// file, with the offset of the first such byte (counted from 0).
TEST(YamlReaderTest, BinaryContentIsNamedWithTheOffsetOfItsFirstByte) {
  EXPECT_EQ(FromStringError(std::string("a: 1\nb: \0\x01\x02\x03", 12)),
            "in.yaml: is a binary file (a NUL byte at offset 8), expected UTF-8 YAML");
  // an executable's first bytes: "\x7F" "ELF" then the class byte 2 ...
  EXPECT_EQ(FromStringError(std::string("\x7F"
                                        "ELF\x02\x01\x01\0\0\0",
                                        10)),
            "in.yaml: is a binary file (control byte 0x02 at offset 4), expected UTF-8 YAML");
  EXPECT_EQ(FromStringError("a: \x1B[1mbold\n"),
            "in.yaml: is a binary file (control byte 0x1B at offset 3), expected UTF-8 YAML");
  EXPECT_EQ(FromStringError("a:\t1\r\nb: 2\r\n"), "");
}

// Bytes that are not UTF-8 (Latin-1 text, an overlong form, a surrogate, a code point beyond
// U+10FFFF, a character cut off at the end): line and column (in characters) of the first.
TEST(YamlReaderTest, BytesThatAreNotUtf8AreNamedAtTheirLineAndColumn) {
  const std::string not_utf8 =
      " does not begin or continue a UTF-8 character here (a binary file, or text saved as "
      "Latin-1 or Windows-1252?), expected UTF-8 YAML";
  EXPECT_EQ(FromStringError("duration: 1\nname: Stra\xDF"
                            "e\n"),
            "in.yaml:2:11: is not UTF-8 text: byte 0xDF" + not_utf8);
  // the column counts characters: "€ " is one character of three bytes and a space
  EXPECT_EQ(FromStringError("a: \xE2\x82\xAC \xE9t\xE9\n"),
            "in.yaml:1:6: is not UTF-8 text: byte 0xE9" + not_utf8);
  EXPECT_EQ(FromStringError("a: \xC0\xAF\n"),
            "in.yaml:1:4: is not UTF-8 text: byte 0xC0" + not_utf8);
  EXPECT_EQ(FromStringError("a: \xED\xA0\x80\n"),
            "in.yaml:1:4: is not UTF-8 text: byte 0xED" + not_utf8);
  EXPECT_EQ(FromStringError("a: \xF4\x90\x80\x80\n"),
            "in.yaml:1:4: is not UTF-8 text: byte 0xF4" + not_utf8);
  EXPECT_EQ(FromStringError("a: \xE2\x82"), "in.yaml:1:4: is not UTF-8 text: byte 0xE2" + not_utf8);
}

// FromFile reads the bytes as they are: a UTF-16 file is named as such, with its path.
TEST(YamlReaderTest, FromFileNamesTheFileThatIsNotUtf8) {
  const std::filesystem::path dir = test_support::FreshTempDir("yaml_reader_utf16");
  const std::filesystem::path file = dir / "route.yaml";
  std::ofstream(file, std::ios::binary) << "\xFF\xFE" << Utf16("waypoints: []\n", true);
  try {
    (void)YamlReader::FromFile(file.string());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              file.string() +
                  ": is UTF-16 text (little-endian, by its byte-order mark), "
                  "expected UTF-8 YAML (save it as UTF-8)");
  }
}

}  // namespace
}  // namespace omnisteer
