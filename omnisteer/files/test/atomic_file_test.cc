#include "omnisteer/files/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <iterator>
#include <stdexcept>
#include <string>

#include "omnisteer/core/test/file_text.h"
#include "omnisteer/core/test/temp_dir.h"

namespace omnisteer {
namespace {

using test_support::ReadText;
using test_support::WriteText;

namespace fs = std::filesystem;

TEST(AtomicFileTest, WritesTheTextAndLeavesNoTemporary) {
  const fs::path dir = test_support::FreshTempDir("atomic_file_write");
  WriteTextAtomically("first\n", dir / "a.txt");
  WriteTextAtomically(std::string("second\0binary", 13), dir / "a.txt");  // replaces it
  EXPECT_EQ(ReadText(dir / "a.txt"), std::string("second\0binary", 13));
  EXPECT_FALSE(fs::exists(dir / "a.txt.tmp"));
}

TEST(AtomicFileTest, AFailedWriteKeepsTheExistingFileAndNamesThePath) {
  const fs::path dir = test_support::FreshTempDir("atomic_file_failed");
  WriteTextAtomically("kept", dir / "b.txt");
  // a folder where the file should be: the rename fails, the folder and b.txt stay
  fs::create_directories(dir / "c.txt" / "inside");
  try {
    WriteTextAtomically("new", dir / "c.txt");
    FAIL() << "expected a runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("c.txt"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "c.txt.tmp"));
  EXPECT_TRUE(fs::is_directory(dir / "c.txt" / "inside"));
  // a missing folder: nothing is created
  EXPECT_THROW(WriteTextAtomically("x", dir / "no" / "such" / "d.txt"), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir / "no"));
  EXPECT_EQ(ReadText(dir / "b.txt"), "kept");
}

TEST(AtomicFileTest, ReplaceFileReplacesCreatesAndRefusesAFolder) {
  const fs::path dir = test_support::FreshTempDir("atomic_file_replace");
  std::error_code ec;
  // no file there yet: moved into place
  WriteText(dir / "new.tmp", "one");
  ReplaceFile(dir / "new.tmp", dir / "a.csv", ec);
  EXPECT_FALSE(ec) << ec.message();
  EXPECT_EQ(ReadText(dir / "a.csv"), "one");
  EXPECT_FALSE(fs::exists(dir / "new.tmp"));
  // a file there: replaced, and the old one is gone rather than left under the temporary name
  WriteText(dir / "new.tmp", "two, longer");
  ReplaceFile(dir / "new.tmp", dir / "a.csv", ec);
  EXPECT_FALSE(ec) << ec.message();
  EXPECT_EQ(ReadText(dir / "a.csv"), "two, longer");
  EXPECT_FALSE(fs::exists(dir / "new.tmp"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  // a folder there: an error, the folder and the new file stay where they are
  fs::create_directories(dir / "b.csv" / "inside");
  WriteText(dir / "new.tmp", "three");
  ReplaceFile(dir / "new.tmp", dir / "b.csv", ec);
  EXPECT_TRUE(ec);
  EXPECT_TRUE(fs::is_directory(dir / "b.csv" / "inside"));
  EXPECT_EQ(ReadText(dir / "new.tmp"), "three");
  // a missing source: an error, the file there is kept
  ReplaceFile(dir / "missing.tmp", dir / "a.csv", ec);
  EXPECT_TRUE(ec);
  EXPECT_EQ(ReadText(dir / "a.csv"), "two, longer");
}

TEST(AtomicFileTest, ReplaceFolderSwapsWholeFoldersAndRefusesAFile) {
  const fs::path dir = test_support::FreshTempDir("atomic_file_replace_folder");
  std::error_code ec;
  // no folder there yet: moved into place
  fs::create_directories(dir / "new");
  WriteText(dir / "new" / "a.csv", "one");
  ReplaceFolder(dir / "new", dir / "run", ec);
  EXPECT_FALSE(ec) << ec.message();
  EXPECT_EQ(ReadText(dir / "run" / "a.csv"), "one");
  EXPECT_FALSE(fs::exists(dir / "new"));
  // a folder there: replaced as a whole, its files that the new one lacks are gone
  fs::create_directories(dir / "new");
  WriteText(dir / "new" / "b.csv", "two");
  ReplaceFolder(dir / "new", dir / "run", ec);
  EXPECT_FALSE(ec) << ec.message();
  EXPECT_FALSE(fs::exists(dir / "run" / "a.csv"));
  EXPECT_EQ(ReadText(dir / "run" / "b.csv"), "two");
  EXPECT_FALSE(fs::exists(dir / "new"));
  EXPECT_FALSE(fs::exists(dir / "new.old"));
  // a file where the folder should be: refused, both stay
  fs::create_directories(dir / "new");
  WriteText(dir / "file", "x");
  ReplaceFolder(dir / "new", dir / "file", ec);
  EXPECT_TRUE(ec);
  EXPECT_EQ(ReadText(dir / "file"), "x");
  EXPECT_TRUE(fs::is_directory(dir / "new"));
}

}  // namespace
}  // namespace omnisteer
