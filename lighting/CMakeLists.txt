pixlit_add_module(lighting
  SOURCES
    src/lighting.cpp
  DEPENDS raster
)
