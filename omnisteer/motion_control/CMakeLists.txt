# motion_control: the composed motion controller of Fig. 4.1 (twist → IK → steering and wheel loops,
# monitors). It runs on a robot: it depends on tracking, wheel_control, kinematics and trajectory,
# never on plant or sim.
omnisteer_add_module(motion_control
  SOURCES motion_controller.cc drive_allocation.cc
  DEPS omnisteer::tracking omnisteer::wheel_control omnisteer::kinematics omnisteer::trajectory
       omnisteer::core)
omnisteer_add_test(motion_control_test
  SOURCES test/motion_controller_test.cc
  DEPS omnisteer::motion_control)
omnisteer_add_test(motion_control_allocation_test
  SOURCES test/allocation_test.cc
  DEPS omnisteer::motion_control)
omnisteer_add_test(motion_control_drive_allocation_test
  SOURCES test/drive_allocation_test.cc
  DEPS omnisteer::motion_control)
