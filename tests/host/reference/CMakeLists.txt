# Tests of host_tools/reference, the double twins of the lib/ stages: each twin against its
# stage in open loop (same inputs), and the rules the twins share. The whole Tracker twin
# against the Tracker: tests/host/sim/twin_test.cpp.
mdptrack_add_host_test(reference SOURCES reference_test.cpp LIBS mdptrack_tools)
