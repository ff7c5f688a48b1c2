# tools: the aerobullet command-line program. Everything above may be used here.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/example_embed.cpp)
add_library(aerobullet_cli STATIC ${CLI_SOURCES})
# yaml-cpp: the system files of `lqr` are read with aero/yaml_fields.h.
target_link_libraries(aerobullet_cli PUBLIC aerobullet_plugin CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp $<BUILD_INTERFACE:aerobullet_warnings>)
target_compile_definitions(aerobullet_cli PRIVATE AEROBULLET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(aerobullet main.cpp)
target_link_libraries(aerobullet PRIVATE aerobullet_cli aerobullet_warnings)
install(TARGETS aerobullet RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The README's embedding quick start, built and run by the tests.
add_executable(aerobullet_example_embed example_embed.cpp)
target_link_libraries(aerobullet_example_embed PRIVATE aerobullet_plugin aerobullet_warnings)
