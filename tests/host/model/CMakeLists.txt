# Tests of lib/model: validation, the model hash, Table I, state indexing.
mdptrack_add_host_test(model SOURCES model_params_test.cpp)
