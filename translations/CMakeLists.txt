# Qt translations: the .ts files are the sources (edited with Qt Linguist, refreshed from the
# code by `cmake --build --preset release --target update_translations`); the .qm files are
# compiled at build time and embedded in the program (app/CMakeLists.txt).
set(STRIA_TS_FILES "${CMAKE_CURRENT_SOURCE_DIR}/stria_zh_CN.ts")
set_source_files_properties(${STRIA_TS_FILES} PROPERTIES OUTPUT_LOCATION "${CMAKE_CURRENT_BINARY_DIR}")
qt5_add_translation(STRIA_QM_FILES ${STRIA_TS_FILES})
add_custom_target(stria_translations DEPENDS ${STRIA_QM_FILES})
set(STRIA_QM_FILES ${STRIA_QM_FILES} PARENT_SCOPE)
set(STRIA_QM_DIR "${CMAKE_CURRENT_BINARY_DIR}" PARENT_SCOPE)

# Refreshes the .ts files from the tr() strings in app/ and widgets/, and the labels of the
# product tables in core marked with QT_TRANSLATE_NOOP (keeps existing translations).
find_program(STRIA_LUPDATE NAMES lupdate lupdate-qt5 HINTS /usr/lib/qt5/bin)
if(STRIA_LUPDATE)
  add_custom_target(update_translations
    COMMAND "${STRIA_LUPDATE}" -I "${CMAKE_SOURCE_DIR}" -locations relative -no-obsolete "${CMAKE_SOURCE_DIR}/app" "${CMAKE_SOURCE_DIR}/widgets" "${CMAKE_SOURCE_DIR}/core/handeye/methods.cpp" -ts ${STRIA_TS_FILES}
    WORKING_DIRECTORY "${CMAKE_SOURCE_DIR}" VERBATIM)
endif()
