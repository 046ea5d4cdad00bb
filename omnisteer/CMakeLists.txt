# One library target per module; the layering is
#   core <- geometry <- kinematics <- trajectory <- scenario <- sim <- io <- sweep <- apps
add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(kinematics)
add_subdirectory(actuators)
add_subdirectory(trajectory)
add_subdirectory(tracking)
add_subdirectory(control)
add_subdirectory(plant)
add_subdirectory(scenario)
add_subdirectory(sim)
add_subdirectory(io)
add_subdirectory(sweep)
add_subdirectory(report)

# umbrella target: omnisteer::omnisteer
add_library(omnisteer_omnisteer INTERFACE)
add_library(omnisteer::omnisteer ALIAS omnisteer_omnisteer)
set_target_properties(omnisteer_omnisteer PROPERTIES EXPORT_NAME omnisteer)
target_link_libraries(omnisteer_omnisteer INTERFACE
  omnisteer_core omnisteer_geometry omnisteer_kinematics omnisteer_actuators omnisteer_trajectory omnisteer_tracking omnisteer_control omnisteer_plant omnisteer_scenario
  omnisteer_sim omnisteer_io omnisteer_sweep omnisteer_report)
install(TARGETS omnisteer_omnisteer EXPORT omnisteerTargets)
