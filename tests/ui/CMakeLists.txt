# GUI tests: Qt Test programs that need an X server with GLX (QOpenGLWidget cannot run on the
# offscreen platform), so CTest starts each under its own Xvfb via xvfb-run.
find_package(Qt6 6.4 REQUIRED COMPONENTS Test Widgets)
find_program(ORIGAMIC_XVFB_RUN xvfb-run)

add_executable(test_ui ModelLightViewTest.cpp)
set_target_properties(test_ui PROPERTIES AUTOMOC ON)
target_link_libraries(test_ui PRIVATE origamic_ui origamic_core origamic_options origamic_test_support Qt6::Test Qt6::Widgets)
target_compile_definitions(test_ui PRIVATE ORIGAMIC_SAMPLE_MODEL="${ORIGAMIC_SAMPLE_MODEL}")

if(ORIGAMIC_XVFB_RUN)
  add_test(NAME ui.ModelLightView
           COMMAND ${ORIGAMIC_XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:test_ui>)
  # Screenshots go to the build tree; point the variable at docs/images to refresh the docs.
  set_tests_properties(ui.ModelLightView PROPERTIES TIMEOUT 180
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;ORIGAMIC_UI_SCREENSHOT_DIR=${CMAKE_CURRENT_BINARY_DIR}/screenshots")
else()
  message(WARNING "xvfb-run not found (Debian packages xvfb, xauth): the GUI tests are not registered.")
endif()

# Plain-QWidget views paint without OpenGL, so they run on the offscreen platform, no X server.
add_executable(test_views ViewsTest.cpp)
set_target_properties(test_views PROPERTIES AUTOMOC ON)
target_link_libraries(test_views PRIVATE origamic_ui origamic_core origamic_options origamic_test_support Qt6::Test Qt6::Widgets)
target_compile_definitions(test_views PRIVATE ORIGAMIC_SAMPLE_MODEL="${ORIGAMIC_SAMPLE_MODEL}"
  ORIGAMIC_DOCS_IMAGES="${CMAKE_SOURCE_DIR}/docs/images")
add_test(NAME ui.views COMMAND test_views)
# Screenshots go to the build tree in test runs; point the variable at docs/images to refresh the docs.
set_tests_properties(ui.views PROPERTIES TIMEOUT 180
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;ORIGAMIC_UI_SCREENSHOT_DIR=${CMAKE_CURRENT_BINARY_DIR}/screenshots")

# The whole studio window: VTK view included, so it needs an X server like test_ui.
add_executable(test_main_window MainWindowTest.cpp)
set_target_properties(test_main_window PROPERTIES AUTOMOC ON)
target_link_libraries(test_main_window PRIVATE origamic_ui origamic_core origamic_options origamic_test_support
  Qt6::Test Qt6::Widgets)
if(ORIGAMIC_XVFB_RUN)
  add_test(NAME ui.MainWindow
           COMMAND ${ORIGAMIC_XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:test_main_window>)
  set_tests_properties(ui.MainWindow PROPERTIES TIMEOUT 600
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;ORIGAMIC_UI_SCREENSHOT_DIR=${CMAKE_CURRENT_BINARY_DIR}/screenshots")
endif()

# The layer-graph editor, its undo command and the teaching panel: plain widgets, offscreen.
add_executable(test_layer_graph LayerGraphTest.cpp)
set_target_properties(test_layer_graph PROPERTIES AUTOMOC ON)
target_link_libraries(test_layer_graph PRIVATE origamic_ui origamic_core origamic_options origamic_test_support
  Qt6::Test Qt6::Widgets)
target_compile_definitions(test_layer_graph PRIVATE ORIGAMIC_SAMPLE_MODEL="${ORIGAMIC_SAMPLE_MODEL}"
  ORIGAMIC_DOCS_IMAGES="${CMAKE_SOURCE_DIR}/docs/images")
add_test(NAME ui.layer_graph COMMAND test_layer_graph)
set_tests_properties(ui.layer_graph PROPERTIES TIMEOUT 300
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;ORIGAMIC_UI_SCREENSHOT_DIR=${CMAKE_CURRENT_BINARY_DIR}/screenshots")

# The 3D pop-up preview: VTK in a QOpenGLWidget, so it needs Xvfb like the model & light view.
add_executable(test_popup_preview PopupPreviewTest.cpp)
set_target_properties(test_popup_preview PROPERTIES AUTOMOC ON)
target_link_libraries(test_popup_preview PRIVATE origamic_ui origamic_core origamic_options origamic_test_support
                      Qt6::Test Qt6::Widgets)
if(ORIGAMIC_XVFB_RUN)
  add_test(NAME ui.PopupPreview
           COMMAND ${ORIGAMIC_XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:test_popup_preview>)
  set_tests_properties(ui.PopupPreview PROPERTIES TIMEOUT 300
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;ORIGAMIC_UI_SCREENSHOT_DIR=${CMAKE_CURRENT_BINARY_DIR}/screenshots")
endif()

# The studio program itself: opens the bundled bunny (no argument), makes the card, saves a picture, quits.
if(ORIGAMIC_XVFB_RUN)
  add_test(NAME ui.studio_smoke
           COMMAND ${CMAKE_COMMAND} -DSTUDIO=$<TARGET_FILE:origamic-studio> -DXVFB_RUN=${ORIGAMIC_XVFB_RUN}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/screenshots/studio-smoke.png
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/StudioSmoke.cmake)
  set_tests_properties(ui.studio_smoke PROPERTIES TIMEOUT 300)
endif()

# The language switch needs the translations the programs embed (built by app/'s lrelease step).
get_target_property(origamic_qm_files origamic ORIGAMIC_QM_FILES)
qt_add_resources(test_main_window "test_main_window_translations" PREFIX /i18n BASE ${PROJECT_BINARY_DIR}/app
                 FILES ${origamic_qm_files})
