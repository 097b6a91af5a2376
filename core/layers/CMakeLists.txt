target_sources(origamic_core PRIVATE Layers.h Layers.cpp LayerGraph.cpp)
