target_sources(origamic_core PRIVATE SheetLayout.h Layout.h LayoutDetail.h Sheet.cpp Contours.cpp Connections.cpp Layout.cpp)
