target_sources(origamic_core PRIVATE Refinement.h Refinement.cpp)
