# control/vision: the camera model and attitude estimation from images. The only
# part of control/ that uses OpenCV (design.md); its own library so that
# aerobullet_control stays OpenCV-free.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d aruco)
file(GLOB VISION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(aerobullet_vision ${VISION_SOURCES})
add_library(aerobullet::vision ALIAS aerobullet_vision)
set_target_properties(aerobullet_vision PROPERTIES EXPORT_NAME vision OUTPUT_NAME aerobullet_vision)
target_include_directories(aerobullet_vision SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(aerobullet_vision PUBLIC aerobullet_control ${OpenCV_LIBS}
  PRIVATE $<BUILD_INTERFACE:aerobullet_warnings>)
install(TARGETS aerobullet_vision EXPORT aerobulletTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
