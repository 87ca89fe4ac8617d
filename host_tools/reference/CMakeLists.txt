# host_tools/reference: the double twins of the lib/ stages, one of each, used by the simulator
# (`lookup`, `online-ref`), `mdptrack guide --reference`, the generators and the studies: the
# Kalman filter and heading hold (estimate), the Tracker's motion trend and velocity lead, the
# target frame and grid state (frame), both refinement engines (the corridor and the rollouts)
# with what they share, and the Tracker's lookup and online modes put together from them.
# tests/host/reference and tests/host/refine compare each twin with its stage, in open loop.
target_sources(mdptrack_tools PRIVATE cv_kalman_reference.cpp motion_trend_reference.cpp
  frame_reference.cpp coarse_lookup.cpp corridor_reference.cpp rollout_reference.cpp
  tracker_reference.cpp)
