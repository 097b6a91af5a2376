target_sources(origamic_core PRIVATE Popup.h Pose.cpp Collision.cpp)
