target_sources(origamic_core PRIVATE Mesh.h LoadProgress.h Mesh.cpp MeshFile.cpp Placement.h Placement.cpp
  Clustering.h Clustering.cpp MeshReaders.h MeshBuild.cpp OffReader.cpp TextChecks.cpp PlyCheck.cpp GltfCheck.cpp VtkReaders.cpp)
