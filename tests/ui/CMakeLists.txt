# GUI tests: Qt Test programs that need an X server with GLX (QOpenGLWidget cannot run on the
# offscreen platform), so CTest starts each under its own Xvfb via xvfb-run.
find_package(Qt6 6.4 REQUIRED COMPONENTS Test Widgets)
find_program(ORIGAMIC_XVFB_RUN xvfb-run)

# origamic_add_gui_test(TARGET NAME SOURCE (XVFB SCREEN | OFFSCREEN) TIMEOUT [DOCS_IMAGES]): a Qt Test
# program on the studio's libraries, registered as NAME. XVFB runs it under its own Xvfb with that screen
# (QOpenGLWidget cannot run offscreen); OFFSCREEN needs no X server. Screenshots go to the build tree;
# point ORIGAMIC_UI_SCREENSHOT_DIR at docs/images to refresh the docs.
function(origamic_add_gui_test target name source platform)
  cmake_parse_arguments(arg "DOCS_IMAGES" "SCREEN;TIMEOUT" "" ${ARGN})
  add_executable(${target} ${source})
  set_target_properties(${target} PROPERTIES AUTOMOC ON)
  target_link_libraries(${target} PRIVATE origamic_ui origamic_core origamic_options origamic_test_support
    Qt6::Test Qt6::Widgets)
  if(arg_DOCS_IMAGES)
    target_compile_definitions(${target} PRIVATE ORIGAMIC_DOCS_IMAGES="${CMAKE_SOURCE_DIR}/docs/images")
  endif()
  set(shots "ORIGAMIC_UI_SCREENSHOT_DIR=${CMAKE_CURRENT_BINARY_DIR}/screenshots")
  if(platform STREQUAL "OFFSCREEN")
    add_test(NAME ${name} COMMAND ${target})
    set_tests_properties(${name} PROPERTIES TIMEOUT ${arg_TIMEOUT} ENVIRONMENT "QT_QPA_PLATFORM=offscreen;${shots}")
  elseif(ORIGAMIC_XVFB_RUN)
    add_test(NAME ${name} COMMAND ${ORIGAMIC_XVFB_RUN} -a -s "-screen 0 ${arg_SCREEN}" $<TARGET_FILE:${target}>)
    set_tests_properties(${name} PROPERTIES TIMEOUT ${arg_TIMEOUT} ENVIRONMENT "QT_QPA_PLATFORM=xcb;${shots}")
  endif()
endfunction()
if(NOT ORIGAMIC_XVFB_RUN)
  message(WARNING "xvfb-run not found (Debian packages xvfb, xauth): the GUI tests are not registered.")
endif()

# The model & light view (VTK in a QOpenGLWidget).
origamic_add_gui_test(test_ui ui.ModelLightView ModelLightViewTest.cpp XVFB SCREEN 1280x1024x24 TIMEOUT 180)
# Plain-QWidget views paint without OpenGL, so they run on the offscreen platform, no X server.
origamic_add_gui_test(test_views ui.views ViewsTest.cpp OFFSCREEN TIMEOUT 180 DOCS_IMAGES)
# The layout view's shelves, shoulders and strips on the bunny's cards: where, click, hover, legend.
origamic_add_gui_test(test_layout_holds ui.layout_holds LayoutHoldsTest.cpp XVFB SCREEN 1280x1024x24 TIMEOUT 300 DOCS_IMAGES)
# The whole studio window: VTK view included.
origamic_add_gui_test(test_main_window ui.MainWindow MainWindowTest.cpp XVFB SCREEN 1600x1000x24 TIMEOUT 600)
# Opening and importing on a worker thread (issues 15 and 16): progress, Cancel, errors, one undo step.
origamic_add_gui_test(test_background_load ui.background_load BackgroundLoadTest.cpp XVFB SCREEN 1600x1000x24 TIMEOUT 120)
# The window as a new user meets it on a 1366 x 768 laptop screen; no card is made, so it takes seconds.
origamic_add_gui_test(test_first_hour ui.first_hour FirstHourTest.cpp XVFB SCREEN 1366x768x24 TIMEOUT 120)
# File › Preferences: the PDF paper and the unit lengths are shown in; no card is made.
origamic_add_gui_test(test_preferences ui.preferences PreferencesTest.cpp XVFB SCREEN 1366x768x24 TIMEOUT 120)
# The layer-graph editor, its undo command and the teaching panel: plain widgets.
origamic_add_gui_test(test_layer_graph ui.layer_graph LayerGraphTest.cpp OFFSCREEN TIMEOUT 300 DOCS_IMAGES)
# The teaching panel on what holds a layer (issue 12): the bunny's cards at 5 and 2 px/mm.
origamic_add_gui_test(test_teaching_hold ui.teaching_hold TeachingHoldTest.cpp XVFB SCREEN 1280x1024x24 TIMEOUT 600 DOCS_IMAGES)
# The Suggestions dock: a search on the bunny at 2 px/mm, Cancel, apply and undo.
origamic_add_gui_test(test_suggestions_panel ui.suggestions SuggestionsPanelTest.cpp XVFB SCREEN 1280x1024x24 TIMEOUT 600)
# The 3D pop-up preview: VTK in a QOpenGLWidget.
origamic_add_gui_test(test_popup_preview ui.PopupPreview PopupPreviewTest.cpp XVFB SCREEN 1280x1024x24 TIMEOUT 300)

# A seeded random session of the whole studio (issue 16): 200 actions here; ORIGAMIC_STRESS_ACTIONS and
# ORIGAMIC_STRESS_SEED run a longer or another one by hand (docs/reliability.md).
origamic_add_gui_test(test_stress_session ui.stress_session StressSessionTest.cpp XVFB SCREEN 1600x1000x24 TIMEOUT 300)

# Autosave under SIGKILL: the program runs itself as the studio to kill (--child), then restores its copy.
origamic_add_gui_test(test_autosave_kill ui.autosave_kill AutosaveKillTest.cpp XVFB SCREEN 1600x1000x24 TIMEOUT 300)

# The studio program itself: opens the bundled bunny (no argument), makes the card, saves a picture, quits.
if(ORIGAMIC_XVFB_RUN)
  add_test(NAME ui.studio_smoke
           COMMAND ${CMAKE_COMMAND} -DSTUDIO=$<TARGET_FILE:origamic-studio> -DXVFB_RUN=${ORIGAMIC_XVFB_RUN}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/screenshots/studio-smoke.png
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/StudioSmoke.cmake)
  set_tests_properties(ui.studio_smoke PROPERTIES TIMEOUT 300)
  # A model that fails to load: the error on stderr and exit 1, never a dialog waiting for ever.
  add_test(NAME ui.studio_screenshot_bad_model
           COMMAND ${CMAKE_COMMAND} -DSTUDIO=$<TARGET_FILE:origamic-studio> -DXVFB_RUN=${ORIGAMIC_XVFB_RUN}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/screenshots/studio-bad-model.png
                   -DMODEL=${PROJECT_SOURCE_DIR}/tests/core/mesh/broken/ply_256_corners.ply
                   "-DEXPECT=line 13;face 0 has 256 corners"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/StudioBadModel.cmake)
  set_tests_properties(ui.studio_screenshot_bad_model PROPERTIES TIMEOUT 180)
endif()

# --help and --version need no display: run with none at all, so no xvfb-run.
add_test(NAME ui.studio_command_line
         COMMAND ${CMAKE_COMMAND} -DSTUDIO=$<TARGET_FILE:origamic-studio> -DVERSION=${PROJECT_VERSION}
                 -DDIR=${CMAKE_CURRENT_BINARY_DIR}/command-line -P ${CMAKE_CURRENT_SOURCE_DIR}/StudioCommandLine.cmake)
set_tests_properties(ui.studio_command_line PROPERTIES TIMEOUT 120)

# The language switch needs the translations the programs embed (built by app/'s lrelease step).
get_target_property(origamic_qm_files origamic ORIGAMIC_QM_FILES)
qt_add_resources(test_main_window "test_main_window_translations" PREFIX /i18n BASE ${PROJECT_BINARY_DIR}/app
                 FILES ${origamic_qm_files})
qt_add_resources(test_stress_session "test_stress_session_translations" PREFIX /i18n BASE ${PROJECT_BINARY_DIR}/app
                 FILES ${origamic_qm_files})
# The .qm files are made by app/'s lrelease target: without it a test built on its own finds no rule for them.
add_dependencies(test_main_window origamic_lrelease)
add_dependencies(test_stress_session origamic_lrelease)
