pixlit_add_module(raster
  SOURCES
    src/raster.cpp
  DEPENDS core
)
