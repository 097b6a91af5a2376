origamic_add_test(test_cli CliTest.cpp)
add_dependencies(test_cli origamic)
# The Qt Linguist sources, read from the source tree to check that every message is translated.
target_compile_definitions(test_cli PRIVATE ORIGAMIC_TRANSLATIONS_DIR="${PROJECT_SOURCE_DIR}/translations")
