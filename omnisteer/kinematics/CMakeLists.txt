omnisteer_add_module(kinematics
  SOURCES wheel_layout.cc inverse_kinematics.cc forward_kinematics.cc
  DEPS omnisteer::geometry omnisteer::core)
omnisteer_add_test(kinematics_test
  SOURCES test/wheel_layout_test.cc test/inverse_kinematics_test.cc
          test/forward_kinematics_test.cc test/allocation_test.cc
  DEPS omnisteer::kinematics GTest::gmock)
