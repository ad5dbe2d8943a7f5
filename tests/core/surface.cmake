# list(APPEND PIXLIT_CORE_TEST_SOURCES <file>_test.cpp)
