# sim: the open-loop rig of the design studies, the scenario file and the run loop with its summary.
omnisteer_add_module(sim
  SOURCES open_loop.cc scenario_file.cc scenario_run.cc summary.cc metrics.cc run_loop.cc sensors.cc
          closed_loop.cc faults.cc closed_loop_file.cc closed_loop_run.cc scenario_keys.cc
  DEPS omnisteer::plant omnisteer::scenario omnisteer::motion_control
  PRIVATE_DEPS fmt::fmt-header-only)

omnisteer_add_test(sim_open_loop_test
  SOURCES test/open_loop_test.cc
  DEPS omnisteer::sim)
omnisteer_add_test(sim_scenario_file_test
  SOURCES test/scenario_file_test.cc
  DEPS omnisteer::sim)
omnisteer_add_test(sim_scenario_run_test
  SOURCES test/scenario_run_test.cc
  DEPS omnisteer::sim)
omnisteer_add_test(sim_metrics_test
  SOURCES test/metrics_test.cc
  DEPS omnisteer::sim)
omnisteer_add_test(sim_sensors_test
  SOURCES test/sensors_test.cc
  DEPS omnisteer::sim)
omnisteer_add_test(sim_closed_loop_test
  SOURCES test/closed_loop_test.cc
  DEPS omnisteer::sim)
omnisteer_add_test(sim_closed_loop_allocation_test
  SOURCES test/closed_loop_allocation_test.cc
  DEPS omnisteer::sim)
