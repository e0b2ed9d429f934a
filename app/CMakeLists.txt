# stria_gui: the workbench (main window, docks, wizards, dialogs), a library so the GUI tests
# drive the same code the program runs. The `stria` executable is the CLI plus `stria gui`.
file(GLOB STRIA_GUI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp"
     "${CMAKE_CURRENT_SOURCE_DIR}/gui/wizards/*.cpp")
# The compiled translations, embedded as Qt resources under :/translations.
set(STRIA_QRC "${CMAKE_CURRENT_BINARY_DIR}/stria_translations.qrc")
set(qrc_body "<RCC><qresource prefix=\"/translations\">\n")
foreach(qm IN LISTS STRIA_QM_FILES)
  get_filename_component(qm_name "${qm}" NAME)
  string(APPEND qrc_body "  <file alias=\"${qm_name}\">${qm}</file>\n")
endforeach()
string(APPEND qrc_body "</qresource></RCC>\n")
file(GENERATE OUTPUT "${STRIA_QRC}" CONTENT "${qrc_body}")
set_source_files_properties("${STRIA_QRC}" PROPERTIES GENERATED ON)
add_library(stria_gui STATIC ${STRIA_GUI_SOURCES} "${STRIA_QRC}")
set_target_properties(stria_gui PROPERTIES AUTOMOC ON AUTORCC ON)
add_dependencies(stria_gui stria_translations)
target_include_directories(stria_gui PUBLIC "${CMAKE_SOURCE_DIR}")
target_link_libraries(stria_gui PUBLIC stria_widgets stria_core Qt5::Widgets Qt5::Svg
                      Qt5::PrintSupport)
vtk_module_autoinit(TARGETS stria_gui MODULES ${VTK_LIBRARIES})

file(GLOB STRIA_APP_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp"
     "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp")
add_executable(stria ${STRIA_APP_SOURCES})
# Whole archive: the resource initialisers and Qt's static registrations must be kept.
target_link_libraries(stria PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,stria_gui>" stria_core)
target_include_directories(stria PRIVATE "${CMAKE_SOURCE_DIR}")
vtk_module_autoinit(TARGETS stria MODULES ${VTK_LIBRARIES})
