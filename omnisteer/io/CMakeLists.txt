# io: result files of a run (time-series CSV, summary JSON).
omnisteer_add_module(io
  SOURCES number_text.cc csv_file.cc csv_writer.cc json_summary.cc closed_loop_output.cc run_description.cc
          output_folder.cc run_files.cc csv_table.cc mat_file.cc
  DEPS omnisteer::sim omnisteer::files nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE_DEPS fmt::fmt-header-only PkgConfig::MATIO)

omnisteer_add_test(io_test
  SOURCES test/number_text_test.cc test/csv_file_test.cc test/csv_writer_test.cc test/json_summary_test.cc test/run_description_test.cc
          test/output_folder_test.cc test/closed_loop_output_test.cc test/mat_file_test.cc
  DEPS omnisteer::io)
