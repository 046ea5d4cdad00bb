omnisteer_add_module(scenario
  SOURCES yaml_reader.cc schema.cc trajectory_file.cc trajectory_generator_file.cc vehicle_file.cc
          data_dir.cc
  DEPS omnisteer::core omnisteer::trajectory omnisteer::plant yaml-cpp)
# where the shipped data (tyres, scenarios) is found: see data_dir.h
target_compile_definitions(omnisteer_scenario PRIVATE
  OMNISTEER_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  OMNISTEER_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/omnisteer")
omnisteer_add_test(scenario_test
  SOURCES test/yaml_reader_test.cc test/schema_test.cc test/trajectory_file_test.cc
          test/trajectory_generator_file_test.cc
  DEPS omnisteer::scenario)
# the `omnisteer trajectory` subcommand end to end (exit codes, CSV), without the main program
omnisteer_add_test(trajectory_command_test
  SOURCES test/trajectory_command_test.cc ${PROJECT_SOURCE_DIR}/apps/omnisteer/trajectory_command.cc
  DEPS omnisteer::scenario omnisteer::io CLI11::CLI11 fmt::fmt-header-only)
# the vehicle: and road: sections of a scenario file, and the data-file lookup
omnisteer_add_test(scenario_vehicle_file_test
  SOURCES test/vehicle_file_test.cc
  DEPS omnisteer::scenario)
