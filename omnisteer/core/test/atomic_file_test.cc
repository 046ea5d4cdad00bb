#include "omnisteer/core/atomic_file.h"
#include "omnisteer/core/test/temp_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace omnisteer {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(AtomicFileTest, WritesTheTextAndLeavesNoTemporary) {
  const fs::path dir = test_support::FreshTempDir("atomic_file_write");
  WriteTextAtomically("first\n", dir / "a.txt");
  WriteTextAtomically(std::string("second\0binary", 13), dir / "a.txt");  // replaces it
  EXPECT_EQ(Read(dir / "a.txt"), std::string("second\0binary", 13));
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
  EXPECT_EQ(Read(dir / "b.txt"), "kept");
}

}  // namespace
}  // namespace omnisteer
