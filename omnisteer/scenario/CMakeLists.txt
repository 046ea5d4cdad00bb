omnisteer_add_module(scenario
  SOURCES yaml_reader.cc
  DEPS omnisteer::core yaml-cpp)
omnisteer_add_test(scenario_test
  SOURCES test/yaml_reader_test.cc
  DEPS omnisteer::scenario)
