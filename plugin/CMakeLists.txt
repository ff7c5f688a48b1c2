# plugin: the Bullet glue. The only folder that includes Bullet (Debian's double-precision build).
find_path(BULLET_INCLUDE_DIR btBulletDynamicsCommon.h PATH_SUFFIXES bullet REQUIRED)
find_library(BULLET_DYNAMICS_F64 BulletDynamics-float64 REQUIRED)
find_library(BULLET_COLLISION_F64 BulletCollision-float64 REQUIRED)
find_library(BULLET_LINEARMATH_F64 LinearMath-float64 REQUIRED)
add_library(aerobullet_bullet INTERFACE)
target_include_directories(aerobullet_bullet SYSTEM INTERFACE ${BULLET_INCLUDE_DIR})
target_compile_definitions(aerobullet_bullet INTERFACE BT_USE_DOUBLE_PRECISION)
target_link_libraries(aerobullet_bullet INTERFACE ${BULLET_DYNAMICS_F64} ${BULLET_COLLISION_F64} ${BULLET_LINEARMATH_F64})

file(GLOB PLUGIN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(aerobullet_plugin ${PLUGIN_SOURCES})
add_library(aerobullet::plugin ALIAS aerobullet_plugin)
set_target_properties(aerobullet_plugin PROPERTIES EXPORT_NAME plugin OUTPUT_NAME aerobullet_plugin)
# The synthetic camera (plugin/camera_*): the vision library (OpenCV core, imgproc, calib3d) plus
# aruco (the markers), imgcodecs (PNG) and videoio (MJPG AVI).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc aruco imgcodecs videoio)
target_link_libraries(aerobullet_plugin PUBLIC aerobullet_control aerobullet_vision aerobullet_bullet
  PRIVATE opencv_aruco opencv_imgcodecs opencv_videoio $<BUILD_INTERFACE:aerobullet_warnings>)
install(TARGETS aerobullet_plugin aerobullet_bullet EXPORT aerobulletTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/aerobullet/plugin
  FILES_MATCHING PATTERN "*.h")
