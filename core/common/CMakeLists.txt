target_sources(origamic_core PRIVATE Geometry.h Raster.h Error.h Plural.h Stopwatch.h Card.h CardPresets.h Memory.h Memory.cpp
  InteriorDistance.h InteriorDistance.cpp)
