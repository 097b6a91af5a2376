target_sources(origamic_core PRIVATE Stability.h Stability.cpp Linkage.cpp)
