origamic_add_test(test_mesh MeshReaderTest.cpp MeshLoadProgressTest.cpp MeshBrokenFileTest.cpp MeshMemoryTest.cpp PlacementTest.cpp MeshTestUtil.h)
