add_library(omnisteer_geometry INTERFACE)
add_library(omnisteer::geometry ALIAS omnisteer_geometry)
set_target_properties(omnisteer_geometry PROPERTIES EXPORT_NAME geometry)
target_include_directories(omnisteer_geometry INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(omnisteer_geometry INTERFACE omnisteer_core Eigen3::Eigen)
install(TARGETS omnisteer_geometry EXPORT omnisteerTargets)
install(FILES pose.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/omnisteer/geometry)
omnisteer_add_test(geometry_test SOURCES test/pose_test.cc DEPS omnisteer::geometry)
