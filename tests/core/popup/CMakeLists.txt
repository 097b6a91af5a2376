origamic_add_test(test_popup PopupTest.cpp)
