target_sources(mdptrack PRIVATE
  src/version.cpp src/command.cpp src/decision.cpp src/tracker.cpp src/ned.cpp src/c_api.cpp)
