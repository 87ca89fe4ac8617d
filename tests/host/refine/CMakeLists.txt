mdptrack_add_host_test(refine SOURCES refine_test.cpp LIBS mdptrack_tools)
