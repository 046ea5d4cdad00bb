# One library target per module; the layering is
#   core <- geometry <- kinematics <- trajectory <- scenario <- apps
add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(kinematics)
add_subdirectory(trajectory)
add_subdirectory(plant)
add_subdirectory(scenario)

# umbrella target: omnisteer::omnisteer
add_library(omnisteer_omnisteer INTERFACE)
add_library(omnisteer::omnisteer ALIAS omnisteer_omnisteer)
set_target_properties(omnisteer_omnisteer PROPERTIES EXPORT_NAME omnisteer)
target_link_libraries(omnisteer_omnisteer INTERFACE
  omnisteer_core omnisteer_geometry omnisteer_kinematics omnisteer_trajectory omnisteer_plant omnisteer_scenario)
install(TARGETS omnisteer_omnisteer EXPORT omnisteerTargets)
