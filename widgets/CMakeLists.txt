# stria_widgets: reusable Qt5 + VTK widgets (live view, 3D scene view, plots). No core logic:
# they show what core/ops computed. Sources are globbed: a new file needs no edit here.
file(GLOB STRIA_WIDGET_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(stria_widgets STATIC ${STRIA_WIDGET_SOURCES})
set_target_properties(stria_widgets PROPERTIES AUTOMOC ON)
target_include_directories(stria_widgets PUBLIC "${CMAKE_SOURCE_DIR}")
target_link_libraries(stria_widgets PUBLIC stria_core Qt5::Widgets ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS stria_widgets MODULES ${VTK_LIBRARIES})
