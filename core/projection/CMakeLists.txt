target_sources(origamic_core PRIVATE Projection.h Projection.cpp)
