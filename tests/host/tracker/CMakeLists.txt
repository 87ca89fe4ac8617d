# version_test.cpp, command_test.cpp, tracker_test.cpp and tracker_capi_test.cpp are portable (also firmware
# tests: tests/firmware/unit); tracker_host_test.cpp (double pipeline, solved fixture) and
# tracker_edges_test.cpp (the edges of the contract, on synthetic tables too) are host-only.
mdptrack_add_host_test(version SOURCES version_test.cpp)
mdptrack_add_host_test(tracker SOURCES command_test.cpp tracker_test.cpp tracker_capi_test.cpp tracker_host_test.cpp
  tracker_edges_test.cpp LIBS mdptrack_tools)

# `--target bench`: lookup_action_agreement_pct, fixed-point pipeline vs double.
mdptrack_add_bench(lookup_agreement COMMAND $<TARGET_FILE:tracker_test> -g TrackerLookupAgreement
  DEPENDS tracker_test)
