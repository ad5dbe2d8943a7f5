# Conformance against Mesa's own fixed-function lighting (OSMesa, offscreen, legacy GL 1.x).
# Host only; built when Mesa's offscreen library is installed (Debian: libosmesa6-dev).
pixlit_find_osmesa("the conformance tests")
if(NOT PIXLIT_OSMESA_FOUND)
  return()
endif()
message(STATUS "pixlit: conformance tests against ${PIXLIT_OSMESA_LIBRARY}")
add_executable(pixlit-tests-conformance
  ${CMAKE_CURRENT_SOURCE_DIR}/gl_conformance_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/osmesa_scene.cpp)
target_include_directories(pixlit-tests-conformance PRIVATE
  ${PIXLIT_OSMESA_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/../lighting)
target_link_libraries(pixlit-tests-conformance PRIVATE pixlit_test_support pixlit::pixlit ${PIXLIT_OSMESA_LIBRARY})
pixlit_use_build_flags(pixlit-tests-conformance)
add_test(NAME conformance COMMAND pixlit-tests-conformance)
set_tests_properties(conformance PROPERTIES LABELS "conformance"
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
