# End-to-end runs of the command-line tool, judged by the independent SVG checker.
find_package(nlohmann_json 3.10 REQUIRED)
origamic_add_test(test_e2e GenerateTest.cpp SuggestTest.cpp)
target_link_libraries(test_e2e PRIVATE origamic_svg_checker nlohmann_json::nlohmann_json)
add_dependencies(test_e2e origamic)
