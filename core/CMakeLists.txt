# stria_core: the whole method, no Qt. Each folder is its own static library so the dependency
# direction (ops -> everything -> geometry) is enforced by the linker, and so a module builds and
# tests on its own. Sources are globbed per folder: a new file needs no edit here.
configure_file(version.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/stria/version.h" @ONLY)

function(stria_module name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "DEPS")
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp")
  if(sources)
    add_library(stria_${name} STATIC ${sources})
    set(scope PUBLIC)
  else()
    add_library(stria_${name} INTERFACE)
    set(scope INTERFACE)
  endif()
  target_include_directories(stria_${name} ${scope} "${CMAKE_SOURCE_DIR}"
                             "${CMAKE_CURRENT_BINARY_DIR}/generated")
  target_link_libraries(stria_${name} ${scope} ${ARG_DEPS})
endfunction()

stria_module(geometry DEPS Eigen3::Eigen opencv_core)
stria_module(camera DEPS stria_geometry opencv_imgproc opencv_calib3d opencv_features2d opencv_aruco)
stria_module(robot DEPS stria_geometry)
stria_module(stripe DEPS stria_geometry opencv_core opencv_imgproc)
stria_module(galvo DEPS stria_camera stria_geometry Ceres::ceres)
stria_module(io DEPS stria_galvo stria_camera stria_robot stria_geometry opencv_imgcodecs nlohmann_json::nlohmann_json)
# The shipped robot descriptions are compiled into stria_io so `--robot-model ur10e` works from
# anywhere (core/io/robot_model_file.h).
file(GLOB STRIA_ROBOT_FILES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/resources/robots/*.yaml")
set(STRIA_BUILTIN_ROBOTS "")
foreach(robot_file IN LISTS STRIA_ROBOT_FILES)
  get_filename_component(robot_name "${robot_file}" NAME_WE)
  file(READ "${robot_file}" robot_yaml)
  string(APPEND STRIA_BUILTIN_ROBOTS
         "      {\"${robot_name}\", R\"STRIA_ROBOT(${robot_yaml})STRIA_ROBOT\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${robot_file}")
endforeach()
configure_file(io/builtin_robots.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_robots.cpp" @ONLY)
target_sources(stria_io PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_robots.cpp")
# The virtual rig; its virtual cell implements the device interfaces and serves them over the
# real protocols, so sim sits above devices (which never includes sim).
stria_module(sim DEPS stria_devices stria_camera stria_robot stria_stripe stria_geometry stria_io opencv_imgcodecs)
# The shipped rig files (resources/rigs/*.yaml) are compiled into stria_sim so `stria demo` and
# `--rig NAME` work from anywhere.
file(GLOB STRIA_RIG_FILES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/resources/rigs/*.yaml")
set(STRIA_BUILTIN_RIGS "")
foreach(rig_file IN LISTS STRIA_RIG_FILES)
  get_filename_component(rig_name "${rig_file}" NAME_WE)
  file(READ "${rig_file}" rig_yaml)
  string(APPEND STRIA_BUILTIN_RIGS "      {\"${rig_name}\", R\"STRIA_RIG_YAML(${rig_yaml})STRIA_RIG_YAML\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${rig_file}")
endforeach()
configure_file(sim/builtin_rigs.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_rigs.cpp" @ONLY)
target_sources(stria_sim PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_rigs.cpp")

stria_module(handeye DEPS stria_camera stria_geometry Ceres::ceres opencv_calib3d)
stria_module(target DEPS stria_geometry)
stria_module(scan DEPS stria_galvo stria_stripe stria_camera stria_io stria_geometry)
# Device interfaces, their virtual backend (the rig in process) and the real backends: Aravis
# cameras, V4L2 through OpenCV, the galvo/laser line protocol, Universal Robots.
stria_module(devices DEPS stria_io stria_robot stria_geometry PkgConfig::ARAVIS opencv_videoio
             opencv_imgcodecs Threads::Threads)
stria_module(ops DEPS stria_devices stria_io stria_scan stria_handeye stria_target stria_galvo stria_stripe stria_camera stria_robot
             stria_geometry stria_sim Ceres::ceres)

add_library(stria_core INTERFACE)
target_link_libraries(stria_core INTERFACE stria_ops stria_devices stria_sim stria_io stria_scan stria_handeye
                      stria_target stria_galvo
                      stria_stripe stria_camera stria_robot stria_geometry)
