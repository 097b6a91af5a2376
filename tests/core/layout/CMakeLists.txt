origamic_add_test(test_layout SheetTest.cpp LayoutTest.cpp LayoutBunnyTest.cpp)
