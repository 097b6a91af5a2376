origamic_add_test(test_cli CliTest.cpp)
add_dependencies(test_cli origamic)
# The Qt Linguist sources, read from the source tree to check that every message is translated.
target_compile_definitions(test_cli PRIVATE ORIGAMIC_TRANSLATIONS_DIR="${PROJECT_SOURCE_DIR}/translations")
# Layer edits are checked through the JSON report.
find_package(nlohmann_json 3.10 REQUIRED)
target_link_libraries(test_cli PRIVATE nlohmann_json::nlohmann_json)
