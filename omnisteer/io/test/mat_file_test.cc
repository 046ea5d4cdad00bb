#include "omnisteer/io/mat_file.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "omnisteer/core/diagnostics.h"

namespace omnisteer::io {
namespace {

TEST(MatFileTest, NamesBecomeMatlabNames) {
  EXPECT_EQ(MatlabName("x"), "x");
  EXPECT_EQ(MatlabName("steer_torque_fl"), "steer_torque_fl");
  EXPECT_EQ(MatlabName("reference.csv"), "reference_csv");
  EXPECT_EQ(MatlabName("3d"), "x3d");
  EXPECT_EQ(MatlabName("_t"), "x_t");
  EXPECT_EQ(MatlabName(""), "x");
  EXPECT_EQ(MatlabName(std::string(80, 'a')).size(), 63u);
}

TEST(MatFileTest, ColumnsWithOneMatlabNameAreRefusedAndNothingIsLeft) {
  CsvTable table;
  table.channels.push_back({"a.b", "", {1.0}});
  table.channels.push_back({"a_b", "", {2.0}});
  table.rows = 1;
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "omnisteer_mat_file_test.mat";
  std::filesystem::remove(path);
  EXPECT_THROW(WriteMatFile(table, nullptr, path), InputError);
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".tmp"));
  table.channels.pop_back();
  WriteMatFile(table, nlohmann::json{{"n", 1}}, path);
  EXPECT_GT(std::filesystem::file_size(path), 128u);  // the v5 header is 128 bytes
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace omnisteer::io
