# Languages: the pseudo locale (every translatable string wrapped in ⟦…⟧, from translations/origamic_zh_CN.ts)
# applied to the command-line tool and the views, and the PDF legend in the chosen language.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Widgets Test LinguistTools)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(ORIGAMIC_PDFTOTEXT pdftotext)
if(NOT ORIGAMIC_PDFTOTEXT)
  message(WARNING "pdftotext not found (Debian package poppler-utils): the PDF legend tests will be skipped.")
  set(ORIGAMIC_PDFTOTEXT "")
endif()

# The pseudo translation: read from the zh_CN sources (never written back), compiled with lrelease.
set(pseudo_ts ${CMAKE_CURRENT_BINARY_DIR}/origamic_pseudo.ts)
set(pseudo_qm ${CMAKE_CURRENT_BINARY_DIR}/origamic_pseudo.qm)
add_custom_command(OUTPUT ${pseudo_qm}
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/pseudo_translation.py
          ${PROJECT_SOURCE_DIR}/translations/origamic_zh_CN.ts ${pseudo_ts}
  COMMAND Qt6::lrelease -silent ${pseudo_ts} -qm ${pseudo_qm}
  DEPENDS ${PROJECT_SOURCE_DIR}/scripts/pseudo_translation.py ${PROJECT_SOURCE_DIR}/translations/origamic_zh_CN.ts
  COMMENT "Pseudo translation origamic_pseudo.qm from translations/origamic_zh_CN.ts")
add_custom_target(origamic_pseudo_translation DEPENDS ${pseudo_qm})
# Tests that use tests/support/PseudoLocale.h.
add_library(origamic_pseudo_locale INTERFACE)
target_link_libraries(origamic_pseudo_locale INTERFACE origamic_test_support Qt6::Widgets)
target_compile_definitions(origamic_pseudo_locale INTERFACE ORIGAMIC_PSEUDO_QM="${pseudo_qm}")
add_dependencies(origamic_pseudo_locale origamic_pseudo_translation)

origamic_add_test(test_language LanguageTest.cpp)
target_link_libraries(test_language PRIVATE origamic_locale)

origamic_add_test(test_cli_languages CliLanguagesTest.cpp)
target_link_libraries(test_cli_languages PRIVATE origamic_pseudo_locale)
add_dependencies(test_cli_languages origamic origamic_pseudo_translation)
target_compile_definitions(test_cli_languages PRIVATE
  ORIGAMIC_TRANSLATIONS_DIR="${PROJECT_SOURCE_DIR}/translations" ORIGAMIC_PDFTOTEXT="${ORIGAMIC_PDFTOTEXT}")

# The views under the pseudo locale; ModelLightView hosts VTK in a QOpenGLWidget, so Xvfb, not offscreen.
add_executable(test_views_pseudo_locale ViewsPseudoLocaleTest.cpp)
set_target_properties(test_views_pseudo_locale PROPERTIES AUTOMOC ON)
target_link_libraries(test_views_pseudo_locale PRIVATE origamic_ui origamic_core origamic_options origamic_pseudo_locale
                      Qt6::Test Qt6::Widgets)
add_dependencies(test_views_pseudo_locale origamic_pseudo_translation)
find_program(ORIGAMIC_XVFB_RUN xvfb-run)
if(ORIGAMIC_XVFB_RUN)
  add_test(NAME i18n.views_pseudo_locale
           COMMAND ${ORIGAMIC_XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:test_views_pseudo_locale>)
  set_tests_properties(i18n.views_pseudo_locale PROPERTIES TIMEOUT 180 LABELS i18n ENVIRONMENT "QT_QPA_PLATFORM=xcb")
else()
  message(WARNING "xvfb-run not found (Debian packages xvfb, xauth): the views' pseudo-locale test is not registered.")
endif()
