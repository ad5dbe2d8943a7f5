namespace pixlit { namespace lighting_placeholder {} }
