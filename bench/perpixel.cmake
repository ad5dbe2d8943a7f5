# pixlit-bench-perpixel: quad-dir / quad-spot at 1920x1080 per path, rung, ISA and thread count.
add_executable(pixlit-bench-perpixel
  ${CMAKE_CURRENT_LIST_DIR}/perpixel/main.cpp
  ${CMAKE_CURRENT_LIST_DIR}/../examples/demo/scene.cpp)
target_include_directories(pixlit-bench-perpixel PRIVATE ${CMAKE_CURRENT_LIST_DIR}/../examples/demo)
target_link_libraries(pixlit-bench-perpixel PRIVATE pixlit::pixlit)
pixlit_use_build_flags(pixlit-bench-perpixel)
