# pixlit_test_support: sources and settings of the shared test helpers (owned by core basics).
target_sources(pixlit_test_support PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/golden.cpp
  ${CMAKE_CURRENT_LIST_DIR}/guarded_buffer.cpp
)
# Where failing image comparisons write actual/expected/diff images unless
# $PIXLIT_TEST_OUTPUT says otherwise.
target_compile_definitions(pixlit_test_support PRIVATE
  PIXLIT_TEST_OUTPUT_DEFAULT="${PROJECT_BINARY_DIR}/test-output")
# Failure images as PNG through the platform's host image I/O when this build has it
# (otherwise image_compare.cpp writes binary PPM itself).
if(TARGET pixlit::platform_io)
  target_link_libraries(pixlit_test_support PUBLIC pixlit::platform_io)
  target_compile_definitions(pixlit_test_support PRIVATE PIXLIT_TEST_HAVE_PNG=1)
endif()
