# Result and input files on the workstation side: atomic writes and whole-file reads, for the
# output writers, the report and the sweeps. Not a robot-side library: the controller's
# libraries (core, geometry, kinematics, trajectory, tracking, wheel_control, motion_control) do no file I/O.
omnisteer_add_module(files
  SOURCES atomic_file.cc read_file.cc
  DEPS omnisteer::core)
omnisteer_add_test(files_test
  SOURCES test/atomic_file_test.cc test/read_file_test.cc
  DEPS omnisteer::files)
