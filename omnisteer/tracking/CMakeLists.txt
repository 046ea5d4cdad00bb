omnisteer_add_module(tracking
  SOURCES locator.cc speed_controller.cc direction_controller.cc body_angle_controller.cc
          twist_controller.cc path_tracker.cc
  DEPS omnisteer::trajectory omnisteer::geometry omnisteer::core)
omnisteer_add_test(tracking_test
  SOURCES test/locator_test.cc test/speed_controller_test.cc test/direction_controller_test.cc
          test/body_angle_controller_test.cc test/twist_controller_test.cc
          test/allocation_test.cc test/path_tracker_test.cc
  DEPS omnisteer::tracking)
