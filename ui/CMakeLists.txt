# keypose_ui: views, models, commands, the analysis runner, playback. Sources are found by glob so
# that each view stays a small file of its own.
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
file(GLOB_RECURSE KP_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(keypose_ui STATIC ${KP_UI_SOURCES} ${CMAKE_SOURCE_DIR}/resources/resources.qrc)
target_include_directories(keypose_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(keypose_ui PRIVATE KP_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(keypose_ui PUBLIC keypose_core Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets
                      Qt6::Concurrent Qt6::Multimedia Qt6::PrintSupport Qt6::Svg
                      QCustomPlotQt6::QCustomPlotQt6)

# Translations: lupdate runs as part of the build (the .ts files stay complete), lrelease makes
# the .qm files, which are embedded under :/i18n.
file(GLOB KP_TS_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/translations/*.ts)
file(GLOB_RECURSE KP_TR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*.h ${CMAKE_SOURCE_DIR}/app/*.cpp)
qt_add_translations(keypose_ui TS_FILES ${KP_TS_FILES} SOURCES ${KP_TR_SOURCES}
                    RESOURCE_PREFIX /i18n LUPDATE_OPTIONS -no-obsolete -locations none)
add_dependencies(keypose_ui update_translations)
