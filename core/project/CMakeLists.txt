target_sources(origamic_core PRIVATE Project.h Project.cpp)
