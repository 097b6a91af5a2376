target_sources(origamic_core PRIVATE Shape.h ShapeDetail.h Shape.cpp Edges.cpp Segmentation.cpp StageImages.cpp)
