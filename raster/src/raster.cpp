namespace pixlit { namespace raster_placeholder {} }
