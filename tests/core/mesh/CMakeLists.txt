origamic_add_test(test_mesh MeshReaderTest.cpp PlacementTest.cpp MeshTestUtil.h)
