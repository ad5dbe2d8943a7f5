// Private: whether the texel-matrix path is compiled at the integer (register-combiner) rungs.
// variant_list.h adds those keys to every set when this is 1; kernel_combiners.inl must then
// implement them. 0 while only the surface-local combiner program exists.
#ifndef PIXLIT_LIGHTING_SRC_PERPIXEL_INTEGER_RUNGS_H
#define PIXLIT_LIGHTING_SRC_PERPIXEL_INTEGER_RUNGS_H

#define PIXLIT_PERPIXEL_TEXEL_MATRIX_INTEGER 0

#endif
