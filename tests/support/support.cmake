# pixlit_test_support: sources and settings of the shared test helpers (owned by core basics).
target_sources(pixlit_test_support PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/golden.cpp
  ${CMAKE_CURRENT_LIST_DIR}/guarded_buffer.cpp
)
# Where failing image comparisons write actual/expected/diff images unless
# $PIXLIT_TEST_OUTPUT says otherwise.
target_compile_definitions(pixlit_test_support PRIVATE
  PIXLIT_TEST_OUTPUT_DEFAULT="${PROJECT_BINARY_DIR}/test-output")
