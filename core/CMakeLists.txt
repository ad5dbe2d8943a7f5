pixlit_add_module(core
  SOURCES
    src/status.cpp
    src/view.cpp
  DEPENDS platform
  PUBLIC_LIBS glm::glm
)
