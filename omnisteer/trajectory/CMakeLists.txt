omnisteer_add_module(trajectory
  SOURCES path.cc waypoints.cc reference_table.cc reference_builder.cc feasibility.cc
          generators.cc speed_profile.cc
  DEPS omnisteer::kinematics omnisteer::geometry omnisteer::core)
omnisteer_add_test(trajectory_test
  SOURCES test/path_test.cc test/reference_builder_test.cc test/reference_table_test.cc
          test/feasibility_test.cc test/generators_test.cc
          test/speed_profile_test.cc
  DEPS omnisteer::trajectory)
