# The demo (README's first command via tools/demo.sh): host only, writes PNGs.
if(PIXLIT_HOST_IO AND TARGET pixlit::platform_io)
  add_executable(pixlit-demo
    ${CMAKE_CURRENT_LIST_DIR}/demo/main.cpp
    ${CMAKE_CURRENT_LIST_DIR}/demo/scene.cpp
    ${CMAKE_CURRENT_LIST_DIR}/demo/font.cpp)
  target_include_directories(pixlit-demo PRIVATE ${CMAKE_CURRENT_LIST_DIR}/demo)
  target_link_libraries(pixlit-demo PRIVATE pixlit::pixlit pixlit::platform_io)
  pixlit_use_build_flags(pixlit-demo)
endif()
