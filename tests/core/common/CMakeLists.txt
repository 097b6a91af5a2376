origamic_add_test(test_common RasterTest.cpp)
