origamic_add_test(test_mesh ClusteringTest.cpp MeshReaderTest.cpp MeshLoadProgressTest.cpp MeshBrokenFileTest.cpp MeshMemoryTest.cpp PlacementTest.cpp MeshTestUtil.h)
