omnisteer_add_module(scenario
  SOURCES yaml_reader.cc trajectory_file.cc
  DEPS omnisteer::core omnisteer::trajectory yaml-cpp)
omnisteer_add_test(scenario_test
  SOURCES test/yaml_reader_test.cc test/trajectory_file_test.cc
  DEPS omnisteer::scenario)
# the `omnisteer trajectory` subcommand end to end (exit codes, CSV), without the main program
omnisteer_add_test(trajectory_command_test
  SOURCES test/trajectory_command_test.cc ${PROJECT_SOURCE_DIR}/apps/omnisteer/trajectory_command.cc
  DEPS omnisteer::scenario CLI11::CLI11 fmt::fmt)
