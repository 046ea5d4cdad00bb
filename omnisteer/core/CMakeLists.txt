omnisteer_add_module(core
  SOURCES diagnostics.cc fresnel.cc interpolation_table.cc
  DEPS Eigen3::Eigen)
omnisteer_add_test(core_test
  SOURCES test/diagnostics_test.cc test/lanes_test.cc
          test/fresnel_test.cc
          test/interpolation_table_test.cc
          test/pt1_test.cc
  DEPS omnisteer::core)
