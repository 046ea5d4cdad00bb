# sweep: many runs of one scenario with varied keys (sweep files, results directory, limit search)
omnisteer_add_module(sweep
  SOURCES sweep_file.cc key_path.cc variants.cc variant_run.cc results_dir.cc sweep_runner.cc
          condition.cc limit_search.cc overrides.cc
  DEPS omnisteer::io omnisteer::scenario nlohmann_json::nlohmann_json yaml-cpp Threads::Threads
  PRIVATE_DEPS fmt::fmt-header-only)

# the MPI distribution, for the tool only (not installed: a user's project need not have MPI)
if(OMNISTEER_WITH_MPI)
  add_library(omnisteer_sweep_mpi STATIC mpi_sweep.cc)
  target_link_libraries(omnisteer_sweep_mpi PUBLIC omnisteer::sweep PRIVATE MPI::MPI_CXX)
  target_compile_definitions(omnisteer_sweep_mpi PUBLIC OMNISTEER_HAVE_MPI=1)
  omnisteer_target_options(omnisteer_sweep_mpi)
endif()

omnisteer_add_test(sweep_test
  SOURCES test/sweep_file_test.cc test/key_path_test.cc test/variants_test.cc
          test/variant_run_test.cc test/results_dir_test.cc test/condition_test.cc
          test/limit_search_test.cc test/sweep_runner_test.cc test/overrides_test.cc
  DEPS omnisteer::sweep)
