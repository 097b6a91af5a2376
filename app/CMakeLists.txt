find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui LinguistTools)
set(CMAKE_AUTOMOC ON)

add_executable(origamic cli/main.cpp cli/SegmentCommand.cpp cli/SegmentCommand.h cli/Arguments.cpp cli/Arguments.h
  cli/GenerateCommand.cpp cli/GenerateCommand.h)
target_include_directories(origamic PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(origamic PRIVATE origamic_core origamic_options Qt6::Core Qt6::Gui)
target_compile_definitions(origamic PRIVATE ORIGAMIC_SAMPLE_MODEL="${ORIGAMIC_SAMPLE_MODEL}")

# Chinese translations: lrelease turns translations/*.ts into .qm at build time and they are embedded as
# :/i18n/origamic_zh_CN.qm and :/i18n/origamic_zh_TW.qm. The build never runs lupdate, so the .ts files in the
# source tree are only rewritten on request: `cmake --build --preset release --target update_translations`
# (scans app/ and ui/, as `lupdate app ui -no-obsolete -locations relative` does), then translate the new entries.
file(GLOB origamic_translatable_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.h
  ${PROJECT_SOURCE_DIR}/ui/views/*.cpp ${PROJECT_SOURCE_DIR}/ui/views/*.h)
qt_add_translations(origamic
  TS_FILES ../translations/origamic_zh_CN.ts ../translations/origamic_zh_TW.ts
  RESOURCE_PREFIX /i18n
  SOURCES ${origamic_translatable_sources}
  LUPDATE_OPTIONS -no-obsolete -locations relative
  LRELEASE_OPTIONS -silent)

install(TARGETS origamic RUNTIME DESTINATION bin)
