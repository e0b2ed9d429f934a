file(GLOB STRIA_APP_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp"
     "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp")
add_executable(stria ${STRIA_APP_SOURCES})
target_link_libraries(stria PRIVATE stria_core)
target_include_directories(stria PRIVATE "${CMAKE_SOURCE_DIR}")
