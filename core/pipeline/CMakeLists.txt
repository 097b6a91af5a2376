target_sources(origamic_core PRIVATE Pipeline.h Pipeline.cpp Stages.h Stages.cpp)
