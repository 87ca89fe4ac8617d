target_sources(mdptrack PRIVATE
  src/observation.cpp src/estimate_types.cpp src/cv_kalman.cpp src/finite_difference.cpp
  src/motion_trend.cpp src/motion_estimator.cpp src/observation_noise.cpp)
