// Private: which part of its ISA's kernels a kernel_<isa>.cpp translation unit compiles.
// A build splits each ISA's compiled variants over PIXLIT_KERNEL_PARTS translation units
// (sources.cmake generates kernel_<isa>_p<N>.cpp, which defines PIXLIT_KERNEL_PART and
// includes kernel_<isa>.cpp) so that they compile in parallel: one TU of every kernel took
// most of a sanitizer or Cortex-M build on one core while the other idled. Part p instantiates
// the variants i with i % PIXLIT_KERNEL_PARTS == p; every part's table lists every compiled
// code, with a null draw where another part holds the kernel (kernel_isa.h find_draw).
// Part 0 keeps the plain names (namespace k_<isa>, variants_<isa>(), the test hooks); part
// p > 0 appends _p<p> to them, so that its copies of the shared non-inline helpers are
// distinct symbols (unreferenced there; --gc-sections drops them from linked programs).
#ifndef PIXLIT_LIGHTING_SRC_PERPIXEL_KERNEL_PART_H
#define PIXLIT_LIGHTING_SRC_PERPIXEL_KERNEL_PART_H

#include "pixlit_perpixel_variants.h"

#ifndef PIXLIT_KERNEL_PART
#define PIXLIT_KERNEL_PART 0
#endif
static_assert(PIXLIT_KERNEL_PARTS >= 1 && PIXLIT_KERNEL_PARTS <= 4, "PIXLIT_KERNEL_PARTS: 1 to 4");
static_assert(PIXLIT_KERNEL_PART >= 0 && PIXLIT_KERNEL_PART < PIXLIT_KERNEL_PARTS, "PIXLIT_KERNEL_PART out of range");

#define PIXLIT_PP_CAT_(a, b) a##b
#define PIXLIT_PP_CAT(a, b) PIXLIT_PP_CAT_(a, b)
#if PIXLIT_KERNEL_PART == 0
#define PIXLIT_PP_PART_NAME(base) base
#else
#define PIXLIT_PP_PART_NAME(base) PIXLIT_PP_CAT(PIXLIT_PP_CAT(base, _p), PIXLIT_KERNEL_PART)
#endif

#endif
