# keypose_ui: views, models, commands, the analysis runner, playback. Sources are found by glob so
# that each view stays a small file of its own. ui/skeleton (the 3D view and gallery) and
# ui/review (the annotation model and its undo commands) are libraries of their own that build
# and test alone; keypose_ui (the workspace) links both.
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
set(KP_QT_LIBS Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Concurrent Qt6::Multimedia
    Qt6::PrintSupport Qt6::Svg QCustomPlotQt6::QCustomPlotQt6)

function(kp_ui_module target folder)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.h)
  if(NOT sources)
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${target} INTERFACE keypose_core ${KP_QT_LIBS} ${ARGN})
    return()
  endif()
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PUBLIC keypose_core ${KP_QT_LIBS} ${ARGN})
endfunction()

kp_ui_module(keypose_ui_skeleton skeleton)
kp_ui_module(keypose_ui_review review)

file(GLOB_RECURSE KP_UI_ALL CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
set(KP_UI_SOURCES ${KP_UI_ALL})
list(FILTER KP_UI_SOURCES EXCLUDE REGEX "/ui/(skeleton|review)/")
add_library(keypose_ui STATIC ${KP_UI_SOURCES} ${CMAKE_SOURCE_DIR}/resources/resources.qrc)
target_include_directories(keypose_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(keypose_ui PRIVATE KP_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(keypose_ui PUBLIC keypose_ui_skeleton keypose_ui_review keypose_core ${KP_QT_LIBS})

# Translations: lupdate runs as part of the build (the .ts files stay complete), lrelease makes
# the .qm files, which are embedded under :/i18n.
file(GLOB KP_TS_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/translations/*.ts)
file(GLOB KP_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/*.cpp)
qt_add_translations(keypose_ui TS_FILES ${KP_TS_FILES} SOURCES ${KP_UI_ALL} ${KP_APP_SOURCES}
                    RESOURCE_PREFIX /i18n LUPDATE_OPTIONS -no-obsolete -locations none)
add_dependencies(keypose_ui update_translations)
