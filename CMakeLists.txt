cmake_minimum_required(VERSION 3.25)
# C is needed too: VTK's imported targets pull in MPI::MPI_C.
project(Stria VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(STRIA_WERROR "Treat compiler warnings as errors" OFF)
option(STRIA_BUILD_TESTS "Build the tests and benchmarks" ON)
set(STRIA_SHARED_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data"
    CACHE PATH "Folder with the real sample data sets (tests skip with a message when absent)")

add_compile_options(-Wall -Wextra)
if(STRIA_WERROR)
  add_compile_options(-Werror)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d features2d videoio aruco)
# GenICam cameras (GigE Vision, USB3 Vision). aravis-0.8.pc requires libusb-1.0's .pc as well.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ARAVIS REQUIRED IMPORTED_TARGET aravis-0.8)
find_package(Threads REQUIRED)
find_package(Ceres REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# The workbench GUI: Qt5 Widgets (VTK 9.1's Qt module is built against Qt5) and VTK.
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Svg PrintSupport LinguistTools Test)
find_package(VTK 9.1 REQUIRED COMPONENTS GUISupportQt RenderingOpenGL2 RenderingCore
             RenderingAnnotation RenderingFreeType RenderingLabel InteractionStyle
             InteractionWidgets FiltersSources FiltersCore CommonCore CommonDataModel IOImage)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

add_subdirectory(core)
add_subdirectory(widgets)
add_subdirectory(translations)
add_subdirectory(app)
if(STRIA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
