# One library target per module; the layering is
#   core <- geometry <- kinematics <- trajectory <- scenario <- sim <- io <- sweep <- apps
# The robot-side libraries (core, geometry, kinematics, trajectory, tracking, wheel_control,
# motion_control) need neither yaml-cpp, fmt, MPI nor file I/O, and the plant comes along with them
# (OMNISTEER_ROBOT_SIDE_ONLY builds just these). `files` (atomic writes, whole-file reads)
# serves the output, report and sweep modules.
add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(kinematics)
add_subdirectory(wheel_control)
add_subdirectory(trajectory)
add_subdirectory(tracking)
add_subdirectory(motion_control)
add_subdirectory(plant)
if(NOT OMNISTEER_ROBOT_SIDE_ONLY)
  add_subdirectory(files)
  add_subdirectory(scenario)
  add_subdirectory(sim)
  add_subdirectory(io)
  add_subdirectory(sweep)
  add_subdirectory(report)
endif()

# umbrella targets (docs/architecture.md):
#   omnisteer::robot      what a robot links: the controller and the vehicle model;
#   omnisteer::omnisteer  the robot side with scenario files, the simulation loop and its
#                         result files (no sweeps, reports, MPI or Chromium);
#   omnisteer::tooling    everything, with the sweeps and the reports (the omnisteer tool).
function(omnisteer_umbrella name)
  add_library(omnisteer_${name} INTERFACE)
  add_library(omnisteer::${name} ALIAS omnisteer_${name})
  set_target_properties(omnisteer_${name} PROPERTIES EXPORT_NAME ${name})
  set(targets ${ARGN})
  list(TRANSFORM targets PREPEND omnisteer_)
  target_link_libraries(omnisteer_${name} INTERFACE ${targets})
  install(TARGETS omnisteer_${name} EXPORT omnisteerTargets)
endfunction()
omnisteer_umbrella(robot core geometry kinematics wheel_control trajectory tracking motion_control plant)
if(OMNISTEER_ROBOT_SIDE_ONLY)
  omnisteer_umbrella(omnisteer robot)
else()
  omnisteer_umbrella(omnisteer robot files scenario sim io)
  omnisteer_umbrella(tooling omnisteer sweep report)
endif()
