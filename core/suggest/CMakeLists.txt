target_sources(origamic_core PRIVATE Suggest.h Suggest.cpp)
