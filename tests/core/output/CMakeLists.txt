origamic_add_test(test_output OutlineTest.cpp ExportTest.cpp)
# The DXF and JSON read-back use dime and nlohmann directly; core keeps them PRIVATE.
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OUTPUT_TEST_DIME REQUIRED IMPORTED_TARGET dime)
target_link_libraries(test_output PRIVATE nlohmann_json::nlohmann_json PkgConfig::OUTPUT_TEST_DIME)
