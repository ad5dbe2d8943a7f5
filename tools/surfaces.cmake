# Surface tools: frame diagnostics report, mesh baker.
add_executable(pixlit-frame-report ${CMAKE_CURRENT_LIST_DIR}/surfaces/frame_report.cpp)
target_include_directories(pixlit-frame-report PRIVATE ${CMAKE_CURRENT_LIST_DIR}/surfaces)
target_link_libraries(pixlit-frame-report PRIVATE pixlit::lighting)
pixlit_use_build_flags(pixlit-frame-report)

add_executable(pixlit-bake-mesh ${CMAKE_CURRENT_LIST_DIR}/surfaces/bake_mesh.cpp)
target_include_directories(pixlit-bake-mesh PRIVATE ${CMAKE_CURRENT_LIST_DIR}/surfaces)
target_link_libraries(pixlit-bake-mesh PRIVATE pixlit::lighting)
pixlit_use_build_flags(pixlit-bake-mesh)
