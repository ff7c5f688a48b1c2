# control: state-space tools and controllers. aero/ and Eigen only (OpenCV only in control/vision/).
file(GLOB CONTROL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The localization controller (seed 001, section 3).
file(GLOB CONTROL_LOCALIZATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/localization/*.cpp)
list(APPEND CONTROL_SOURCES ${CONTROL_LOCALIZATION_SOURCES})
add_library(aerobullet_control ${CONTROL_SOURCES})
add_library(aerobullet::control ALIAS aerobullet_control)
set_target_properties(aerobullet_control PROPERTIES EXPORT_NAME control OUTPUT_NAME aerobullet_control)
target_link_libraries(aerobullet_control PUBLIC aerobullet_aero PRIVATE $<BUILD_INTERFACE:aerobullet_warnings>)
install(TARGETS aerobullet_control EXPORT aerobulletTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/aerobullet/control
  FILES_MATCHING PATTERN "*.h")

# Attitude from images (OpenCV): its own target, aerobullet_vision.
add_subdirectory(vision)
