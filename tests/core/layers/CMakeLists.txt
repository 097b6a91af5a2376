origamic_add_test(test_layers LayersTest.cpp)
