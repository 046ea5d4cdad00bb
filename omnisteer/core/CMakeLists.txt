omnisteer_add_module(core
  SOURCES atomic_file.cc diagnostics.cc fresnel.cc interpolation_table.cc
  DEPS Eigen3::Eigen)
if(OMNISTEER_ARCH)
  target_compile_options(omnisteer_core PUBLIC -march=${OMNISTEER_ARCH})
endif()
omnisteer_add_test(core_test
  SOURCES test/atomic_file_test.cc test/diagnostics_test.cc test/lanes_test.cc
          test/fresnel_test.cc
          test/interpolation_table_test.cc
          test/pt1_test.cc
  DEPS omnisteer::core)
