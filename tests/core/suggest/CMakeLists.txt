origamic_add_test(test_suggest SuggestTest.cpp)
