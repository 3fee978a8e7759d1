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

# The shared UI types (the time cursor) in a library of their own, so that the skeleton and
# review libraries can use them (their moc code included) without linking the workspace.
add_library(keypose_ui_shared STATIC ${CMAKE_CURRENT_SOURCE_DIR}/time_cursor.h)
set_target_properties(keypose_ui_shared PROPERTIES LINKER_LANGUAGE CXX)
target_include_directories(keypose_ui_shared PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(keypose_ui_shared PUBLIC Qt6::Core)

kp_ui_module(keypose_ui_skeleton skeleton keypose_ui_shared)
kp_ui_module(keypose_ui_review review keypose_ui_shared)

file(GLOB_RECURSE KP_UI_ALL CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
set(KP_UI_SOURCES ${KP_UI_ALL})
list(FILTER KP_UI_SOURCES EXCLUDE REGEX "/ui/(skeleton|review)/|/ui/time_cursor.h$")
add_library(keypose_ui STATIC ${KP_UI_SOURCES} ${CMAKE_SOURCE_DIR}/resources/resources.qrc)
target_include_directories(keypose_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(keypose_ui PRIVATE KP_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(keypose_ui PUBLIC keypose_ui_skeleton keypose_ui_review keypose_ui_shared keypose_core
                      ${KP_QT_LIBS})

# Translations: the build runs lupdate whenever a source changes (so the .ts files stay complete
# and up to date), then lrelease; the .qm files are embedded under :/i18n. Nothing runs when no
# source changed, so a rebuild with no change is a no-op. lupdate rewrites the .ts, so the .ts is
# not an input of its own step (ninja would then find that step out of date on every build): a
# stamp file stands for "lupdate ran", and lrelease depends on the stamp and on the .ts (which a
# translator edits by hand).
file(GLOB KP_TS_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/translations/*.ts)
file(GLOB KP_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/*.cpp)
set(KP_QRC_ENTRIES "")
set(KP_QM_FILES "")
foreach(ts ${KP_TS_FILES})
  get_filename_component(base ${ts} NAME_WE)
  set(qm ${CMAKE_CURRENT_BINARY_DIR}/i18n/${base}.qm)
  set(stamp ${CMAKE_CURRENT_BINARY_DIR}/i18n/${base}.lupdate-stamp)
  add_custom_command(OUTPUT ${stamp}
    # The include paths let lupdate read each class's header ("timeline/x.h"), so that its
    # context is the class's full name (kp::ui::X), the one tr() looks up at run time.
    COMMAND Qt6::lupdate -silent -no-obsolete -locations none -I ${CMAKE_CURRENT_SOURCE_DIR}
            -I ${CMAKE_SOURCE_DIR}/core ${KP_UI_ALL} ${KP_APP_SOURCES} -ts ${ts}
    COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
    DEPENDS ${KP_UI_ALL} ${KP_APP_SOURCES}
    COMMENT "Translations: lupdate for ${base}")
  add_custom_command(OUTPUT ${qm}
    COMMAND Qt6::lrelease -silent ${ts} -qm ${qm}
    DEPENDS ${stamp} ${ts}
    COMMENT "Translations: lrelease for ${base}")
  list(APPEND KP_QM_FILES ${qm})
  string(APPEND KP_QRC_ENTRIES "    <file>${base}.qm</file>\n")
endforeach()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/i18n/translations.qrc.in
     "<RCC>\n  <qresource prefix=\"/i18n\">\n${KP_QRC_ENTRIES}  </qresource>\n</RCC>\n")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/i18n/translations.qrc.in
               ${CMAKE_CURRENT_BINARY_DIR}/i18n/translations.qrc COPYONLY)
qt_add_resources(KP_TRANSLATION_RESOURCES ${CMAKE_CURRENT_BINARY_DIR}/i18n/translations.qrc)
set_source_files_properties(${KP_TRANSLATION_RESOURCES} PROPERTIES OBJECT_DEPENDS "${KP_QM_FILES}")
target_sources(keypose_ui PRIVATE ${KP_TRANSLATION_RESOURCES})
add_custom_target(kp_translations DEPENDS ${KP_QM_FILES})
add_dependencies(keypose_ui kp_translations)
