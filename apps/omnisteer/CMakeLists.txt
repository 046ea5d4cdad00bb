add_executable(omnisteer main.cc trajectory_command.cc kinematics_command.cc tire_command.cc
               run_command.cc validate_command.cc sweep_command.cc limit_command.cc
               report_command.cc)
target_include_directories(omnisteer PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(omnisteer PRIVATE omnisteer::omnisteer CLI11::CLI11 fmt::fmt
                      nlohmann_json::nlohmann_json)
if(OMNISTEER_WITH_MPI)
  target_link_libraries(omnisteer PRIVATE omnisteer_sweep_mpi)
endif()
omnisteer_target_options(omnisteer)
install(TARGETS omnisteer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
