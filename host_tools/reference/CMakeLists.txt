# host_tools/reference: the double twins of the lib/ stages, used by the simulator (`lookup`,
# `online-ref`), `mdptrack guide --reference` and the studies: the Kalman filter and heading
# hold (estimate), the Tracker's motion trend and velocity lead, the target frame and grid
# state (frame), and the Tracker's lookup and online modes put together from them.
target_sources(mdptrack_tools PRIVATE cv_kalman_reference.cpp motion_trend_reference.cpp
  frame_reference.cpp tracker_reference.cpp)
