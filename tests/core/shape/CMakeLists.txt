origamic_add_test(test_shape ShapeTest.cpp)
