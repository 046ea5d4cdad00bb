omnisteer_add_module(core
  SOURCES atomic_file.cc diagnostics.cc fresnel.cc interpolation_table.cc read_file.cc
  DEPS Eigen3::Eigen)
if(OMNISTEER_ARCH)
  target_compile_options(omnisteer_core PUBLIC -march=${OMNISTEER_ARCH})
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13 AND
     OMNISTEER_ARCH MATCHES "v4|avx512")
    # GCC 12 warns of an uninitialised value inside its own AVX-512 intrinsics (the purposely
    # undefined _mm512_undefined_pd and _mm256_undefined_pd; GCC bug 105593, fixed in GCC 13)
    # wherever Eigen's AVX-512 kernels are inlined; it comes with the instruction set, so it
    # travels with the flag. Builds for x86-64-v3 keep both warnings.
    target_compile_options(omnisteer_core PUBLIC -Wno-uninitialized -Wno-maybe-uninitialized)
  endif()
endif()
omnisteer_add_test(core_test
  SOURCES test/atomic_file_test.cc test/diagnostics_test.cc test/lanes_test.cc
          test/read_file_test.cc
          test/fresnel_test.cc
          test/interpolation_table_test.cc
          test/pt1_test.cc
  DEPS omnisteer::core)
