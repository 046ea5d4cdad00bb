omnisteer_add_module(core
  SOURCES diagnostics.cc fresnel.cc
  DEPS Eigen3::Eigen)
omnisteer_add_test(core_test
  SOURCES test/diagnostics_test.cc test/fresnel_test.cc
  DEPS omnisteer::core)
