find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets LinguistTools)
set(CMAKE_AUTOMOC ON)

# The subcommands as a library: the program's main, and the fuzz target of the argument parsers (tests/fuzz).
add_library(origamic_cli STATIC cli/SegmentCommand.cpp cli/SegmentCommand.h cli/Arguments.cpp cli/Arguments.h
  cli/GenerateCommand.cpp cli/GenerateCommand.h cli/SuggestCommand.cpp cli/SuggestCommand.h)
target_include_directories(origamic_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(origamic_cli PUBLIC origamic_core origamic_locale origamic_options Qt6::Core Qt6::Gui)

add_executable(origamic cli/main.cpp)
target_link_libraries(origamic PRIVATE origamic_cli origamic_options)

add_executable(origamic-studio studio/main.cpp)
target_link_libraries(origamic-studio PRIVATE origamic_ui origamic_core origamic_options Qt6::Widgets)

# Chinese translations: lrelease turns translations/*.ts into .qm at build time and both programs embed them
# as :/i18n/origamic_zh_CN.qm and :/i18n/origamic_zh_TW.qm. The build never runs lupdate, so the .ts files in the
# source tree are only rewritten on request: `cmake --build --preset release --target update_translations`
# (scans app/ and ui/, as `lupdate app ui -no-obsolete -locations relative` does), then translate the new entries.
file(GLOB_RECURSE origamic_translatable_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h
  ${PROJECT_SOURCE_DIR}/ui/*.cpp ${PROJECT_SOURCE_DIR}/ui/*.h)
qt_add_translations(origamic
  TS_FILES ../translations/origamic_zh_CN.ts ../translations/origamic_zh_TW.ts
  SOURCES ${origamic_translatable_sources}
  # ui/ sources include their headers as "views/X.h": without ui/ on the path lupdate loses the namespace
  # origamic::ui and writes contexts ("LayoutView") that tr() never looks up.
  INCLUDE_DIRECTORIES ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/ui ${PROJECT_SOURCE_DIR}/core
  QM_FILES_OUTPUT_VARIABLE origamic_qm_files
  LUPDATE_OPTIONS -no-obsolete -locations relative
  LRELEASE_OPTIONS -silent)
set_target_properties(origamic PROPERTIES ORIGAMIC_QM_FILES "${origamic_qm_files}")  # for tests that switch language
foreach(program origamic origamic-studio)
  qt_add_resources(${program} "${program}_translations" PREFIX /i18n BASE ${CMAKE_CURRENT_BINARY_DIR}
                   FILES ${origamic_qm_files})
endforeach()

install(TARGETS origamic origamic-studio RUNTIME DESTINATION bin)
