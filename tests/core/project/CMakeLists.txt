origamic_add_test(test_project ProjectTest.cpp)
# The tests damage saved files through nlohmann directly; core keeps it PRIVATE.
find_package(nlohmann_json 3.10 REQUIRED)
target_link_libraries(test_project PRIVATE nlohmann_json::nlohmann_json)
# The example in the format's documentation must stay a file this build reads.
target_compile_definitions(test_project PRIVATE
  ORIGAMIC_PROJECT_FORMAT_DOC="${PROJECT_SOURCE_DIR}/docs/project-format.md")
