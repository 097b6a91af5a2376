# Independent SVG layout checker: parses only the exported drawing, never core/ headers or code.
find_package(pugixml REQUIRED CONFIG)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(origamic_svg_checker STATIC SvgChecker.cpp SvgChecker.h)
target_include_directories(origamic_svg_checker PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(origamic_svg_checker PRIVATE origamic_options pugixml::pugixml Eigen3::Eigen)

add_executable(check_card_svg check_card_svg.cpp)
target_link_libraries(check_card_svg PRIVATE origamic_svg_checker origamic_options)

origamic_add_test(test_svg_checker SvgCheckerTest.cpp)
target_link_libraries(test_svg_checker PRIVATE origamic_svg_checker)
target_compile_definitions(test_svg_checker PRIVATE CHECK_CARD_SVG_EXE="$<TARGET_FILE:check_card_svg>")
add_dependencies(test_svg_checker check_card_svg)
