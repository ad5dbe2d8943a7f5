# core basics: fixed point, colour, views, and the shared test support code
list(APPEND PIXLIT_CORE_TEST_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/fixed_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/color_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/view_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/support_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/support_host_io_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/core_golden_test.cpp
)
