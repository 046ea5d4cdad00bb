# motion-controller blocks (§4.3.5, App. B.4): they run on a robot, so never depend on plant
omnisteer_add_module(wheel_control
  SOURCES steering_controller.cc steering_observer.cc wheel_speed_controller.cc wheel_observer.cc
  DEPS omnisteer::core omnisteer::geometry)
omnisteer_add_test(wheel_control_test
  SOURCES test/steering_controller_test.cc test/steering_observer_test.cc
          test/wheel_speed_controller_test.cc test/wheel_observer_test.cc
  DEPS omnisteer::wheel_control)
omnisteer_add_test(wheel_control_allocation_test
  SOURCES test/allocation_test.cc
  DEPS omnisteer::wheel_control)
