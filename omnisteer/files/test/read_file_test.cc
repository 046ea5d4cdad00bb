#include "omnisteer/files/read_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "omnisteer/core/test/temp_dir.h"

namespace omnisteer {
namespace {

namespace fs = std::filesystem;

TEST(ReadFileTest, GivesTheBytesAsTheyAreOrWhyNot) {
  const fs::path dir = test_support::FreshTempDir("read_file");
  // every byte kept: NUL, CR LF, no final newline, and an empty file
  const std::string bytes("a\0b\r\nc", 6);
  std::ofstream(dir / "bytes.bin", std::ios::binary) << bytes;
  std::ofstream(dir / "empty.txt").close();
  const FileContents read = ReadWholeFile(dir / "bytes.bin");
  EXPECT_EQ(read.failure, ReadFailure::kNone);
  EXPECT_EQ(read.text, bytes);
  EXPECT_TRUE(read.reason.empty());
  const FileContents empty = ReadWholeFile(dir / "empty.txt");
  EXPECT_EQ(empty.failure, ReadFailure::kNone);
  EXPECT_TRUE(empty.text.empty());

  const FileContents missing = ReadWholeFile(dir / "nope.txt");
  EXPECT_EQ(missing.failure, ReadFailure::kMissing);
  EXPECT_EQ(missing.reason, "missing");
  EXPECT_TRUE(missing.text.empty());
  const FileContents directory = ReadWholeFile(dir);
  EXPECT_EQ(directory.failure, ReadFailure::kDirectory);
  EXPECT_EQ(directory.reason, "is a directory, expected a file");
}

}  // namespace
}  // namespace omnisteer
