# plant: the vehicle model (tyre first; chassis, wheels, roads and motors follow).
omnisteer_add_module(plant
  SOURCES
    tyre/tir_file.cc
    tyre/magic_formula_params.cc
    tyre/magic_formula.cc
    tyre/relaxation.cc
    road/road.cc
    vehicle_params.cc
    vehicle_model.cc
    step_stability.cc
  DEPS omnisteer::core omnisteer::geometry)
omnisteer_add_test(plant_step_stability_test
  SOURCES test/step_stability_test.cc
  DEPS omnisteer::plant)
omnisteer_add_test(tyre_tir_file_test
  SOURCES tyre/test/tir_file_test.cc
  DEPS omnisteer::plant)
omnisteer_add_test(tyre_magic_formula_params_test
  SOURCES tyre/test/magic_formula_params_test.cc
  DEPS omnisteer::plant)
omnisteer_add_test(tyre_magic_formula_test
  SOURCES tyre/test/magic_formula_test.cc
  DEPS omnisteer::plant)
omnisteer_add_test(tyre_magic_formula_61_test
  SOURCES tyre/test/magic_formula_61_test.cc
  DEPS omnisteer::plant)
omnisteer_add_test(tyre_relaxation_test
  SOURCES tyre/test/relaxation_test.cc
  DEPS omnisteer::plant)
omnisteer_add_test(plant_road_test
  SOURCES road/test/road_test.cc
  DEPS omnisteer::plant)
omnisteer_add_test(plant_vehicle_model_test
  SOURCES test/vehicle_model_test.cc
  DEPS omnisteer::plant)
omnisteer_add_test(plant_vehicle_stages_test
  SOURCES test/vehicle_stages_test.cc
  DEPS omnisteer::plant)
omnisteer_add_test(plant_vehicle_warnings_test
  SOURCES test/vehicle_warnings_test.cc
  DEPS omnisteer::plant)
omnisteer_add_test(plant_vehicle_allocation_test
  SOURCES test/vehicle_allocation_test.cc
  DEPS omnisteer::plant)
# The step's two hot files at -O3 in optimised builds (their loops over lanes unroll; the plant
# step in bench/vehicle_bench 5 % faster)
set_source_files_properties(tyre/magic_formula.cc
  PROPERTIES COMPILE_OPTIONS "$<$<NOT:$<CONFIG:Debug>>:-O3>")
# The vehicle step without floating-point contraction: GCC fuses a·b + c into one FMA wherever
# its optimiser happens to find the product and the sum together (-ffp-contract=fast), so a
# change of the step's code that keeps every operation (a stage moved into its own function,
# a constant read from another struct) could still change the last bits of a result. Without
# it every result of the step follows from the operations as written (and is as fast: the
# step's time is in its transcendental functions and the Magic Formula, which keeps them).
set_source_files_properties(vehicle_model.cc
  PROPERTIES COMPILE_OPTIONS "$<$<NOT:$<CONFIG:Debug>>:-O3>;-ffp-contract=off")
