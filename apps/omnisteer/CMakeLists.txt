# The command-line tool. Every subcommand but `sweep` is compiled once (an object library whose
# include path and libraries both programs inherit); main.cc and the sweep command go into each.
add_library(omnisteer_cli_commands OBJECT trajectory_command.cc kinematics_command.cc
            tire_command.cc run_command.cc validate_command.cc limit_command.cc report_command.cc
            keys_command.cc)
target_include_directories(omnisteer_cli_commands PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(omnisteer_cli_commands PUBLIC omnisteer::tooling CLI11::CLI11 fmt::fmt-header-only
                      nlohmann_json::nlohmann_json)
omnisteer_target_options(omnisteer_cli_commands)

add_executable(omnisteer main.cc sweep_command.cc)
target_link_libraries(omnisteer PRIVATE omnisteer_cli_commands)
omnisteer_target_options(omnisteer)
if(OMNISTEER_WITH_STATIC_PROGRAM)
  target_link_options(omnisteer PRIVATE -static)
endif()
install(TARGETS omnisteer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(OMNISTEER_WITH_MPI)
  # The same program with the MPI sweep. `omnisteer` itself does not load the MPI libraries
  # (they cost every start of it milliseconds); started by mpirun for `sweep` it replaces
  # itself by omnisteer-mpi from its own directory (exec), so `mpirun -np N omnisteer sweep`
  # works as documented.
  add_executable(omnisteer-mpi main.cc sweep_command.cc)
  target_link_libraries(omnisteer-mpi PRIVATE omnisteer_cli_commands omnisteer_sweep_mpi)
  omnisteer_target_options(omnisteer-mpi)
  target_compile_definitions(omnisteer PRIVATE OMNISTEER_MPI_PROGRAM="omnisteer-mpi")
  add_dependencies(omnisteer omnisteer-mpi)
  install(TARGETS omnisteer-mpi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
