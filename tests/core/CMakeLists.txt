pixlit_add_test_suite(core SOURCES core_smoke_test.cpp)
