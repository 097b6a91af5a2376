origamic_add_test(test_cli CliTest.cpp)
add_dependencies(test_cli origamic)
