# One library target per module; the layering is
#   core <- geometry <- kinematics <- trajectory <- scenario <- sim <- io <- sweep <- apps
# The robot-side libraries (core, geometry, kinematics, trajectory, tracking, actuators,
# control) need neither yaml-cpp, fmt, MPI nor file I/O, and the plant comes along with them
# (OMNISTEER_ROBOT_SIDE_ONLY builds just these). `files` (atomic writes, whole-file reads)
# serves the output, report and sweep modules.
add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(kinematics)
add_subdirectory(actuators)
add_subdirectory(trajectory)
add_subdirectory(tracking)
add_subdirectory(control)
add_subdirectory(plant)
set(omnisteer_modules core geometry kinematics actuators trajectory tracking control plant)
if(NOT OMNISTEER_ROBOT_SIDE_ONLY)
  add_subdirectory(files)
  add_subdirectory(scenario)
  add_subdirectory(sim)
  add_subdirectory(io)
  add_subdirectory(sweep)
  add_subdirectory(report)
  list(APPEND omnisteer_modules files scenario sim io sweep report)
endif()

# umbrella target: omnisteer::omnisteer
add_library(omnisteer_omnisteer INTERFACE)
add_library(omnisteer::omnisteer ALIAS omnisteer_omnisteer)
set_target_properties(omnisteer_omnisteer PROPERTIES EXPORT_NAME omnisteer)
list(TRANSFORM omnisteer_modules PREPEND omnisteer_)
target_link_libraries(omnisteer_omnisteer INTERFACE ${omnisteer_modules})
install(TARGETS omnisteer_omnisteer EXPORT omnisteerTargets)
