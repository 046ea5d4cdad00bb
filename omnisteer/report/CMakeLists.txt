# report: run folders → one self-contained HTML report (and PNG figures through Chromium).
omnisteer_add_module(report
  SOURCES run_folder.cc decimate.cc report_page.cc png_export.cc sweep_folder.cc sweep_page.cc
  DEPS omnisteer::core omnisteer::files nlohmann_json::nlohmann_json
  PRIVATE_DEPS omnisteer::io omnisteer::scenario omnisteer::sweep)

omnisteer_add_test(report_test
  SOURCES test/run_folder_test.cc test/decimate_test.cc test/report_page_test.cc
          test/sweep_folder_test.cc
  DEPS omnisteer::report)
