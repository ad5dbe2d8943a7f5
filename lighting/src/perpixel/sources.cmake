# lighting/perpixel: per-pixel paths, precision rungs, variants, render entry point.
#
# PIXLIT_VARIANTS: which per-pixel kernel variants this build compiles: "all", or a list of
# the sets demo, quad_dir, diffuse_dir, quad_spot, tests (see variant_list.h) and of single
# keys in the text form of format_variant_key(), e.g.
#   -DPIXLIT_VARIANTS=surface_local/register_combiners/L1[d]/nm+ss
# (path/rung/L<n>[p|d per light]/features joined by '+', '-' for none; features: spot att
# spec sep lv nm tex ss ppatt). A key is checked here (syntax, canonical form: the message
# gives the canonical text) and again by the compiler against parse_variant_key(). A
# bare-metal build lists only its scenes' keys; a draw needing any other key returns
# Status::variant_not_compiled.
# Bare-metal default: the sets the tests use that fit a 4 MiB code budget next to the rest.
if(PIXLIT_BARE_METAL)
  set(_pp_default "quad_dir;tests")
else()
  set(_pp_default "all")
endif()
set(PIXLIT_VARIANTS "${_pp_default}" CACHE STRING
    "Per-pixel kernel variants to compile: all, or a list of the sets demo;quad_dir;diffuse_dir;quad_spot;tests and of keys such as texel_matrix/float_exact/L1[d]/spec+nm+ss")
set(_pp_sets demo quad_dir diffuse_dir quad_spot tests)
set(_pp_paths per_vertex surface_local texel_matrix reference)
set(_pp_rungs float_exact float_fast cube_map combiner_newton register_combiners none)
set(_pp_features spot att spec sep lv nm tex ss ppatt)
string(REPLACE ";" " " _pp_sets_text "${_pp_sets}")
string(REPLACE ";" " " _pp_paths_text "${_pp_paths}")
string(REPLACE ";" " " _pp_rungs_text "${_pp_rungs}")
string(REPLACE ";" " " _pp_features_text "${_pp_features}")
file(STRINGS ${CMAKE_CURRENT_LIST_DIR}/integer_rungs.h _pp_tm_int
     REGEX "^#define PIXLIT_PERPIXEL_TEXEL_MATRIX_INTEGER 1")

# _pp_format_key(<out> path rung lights mask features): the format_variant_key() text.
function(_pp_format_key out path rung lights mask features)
  list(GET _pp_paths ${path} _p)
  list(GET _pp_rungs ${rung} _r)
  set(_kinds "")
  if(lights GREATER 0)
    math(EXPR _last "${lights} - 1")
    foreach(_i RANGE 0 ${_last})
      math(EXPR _bit "(${mask} >> ${_i}) & 1")
      if(_bit)
        list(APPEND _kinds p)
      else()
        list(APPEND _kinds d)
      endif()
    endforeach()
  endif()
  string(REPLACE ";" "," _kinds "${_kinds}")
  set(_f "")
  foreach(_i RANGE 0 8)
    math(EXPR _bit "(${features} >> ${_i}) & 1")
    if(_bit)
      list(GET _pp_features ${_i} _n)
      list(APPEND _f ${_n})
    endif()
  endforeach()
  if(_f STREQUAL "")
    set(_f "-")
  endif()
  string(REPLACE ";" "+" _f "${_f}")
  set(${out} "${_p}/${_r}/L${lights}[${_kinds}]/${_f}" PARENT_SCOPE)
endfunction()

# _pp_parse_key(<out code> text): the VariantCode of a key (variant.h's encode()), or a
# configure error that names the key and what is wrong with it.
function(_pp_parse_key out text)
  set(_err "PIXLIT_VARIANTS: '${text}' is neither a set (all ${_pp_sets_text}) nor a valid variant key:")
  if(NOT text MATCHES "^([a-z_]+)/([a-z_]+)/L([0-9]+)\\[([a-z,]*)\\]/([-a-z+]+)$")
    message(FATAL_ERROR "${_err} expected path/rung/L<n>[p|d,...]/features, e.g. texel_matrix/float_exact/L1[d]/spec+nm+ss")
  endif()
  set(_pname ${CMAKE_MATCH_1})
  set(_rname ${CMAKE_MATCH_2})
  set(_lights ${CMAKE_MATCH_3})
  set(_kinds "${CMAKE_MATCH_4}")
  set(_fnames "${CMAKE_MATCH_5}")
  list(FIND _pp_paths ${_pname} _path)
  if(_path LESS 0)
    message(FATAL_ERROR "${_err} unknown path '${_pname}' (known: ${_pp_paths_text})")
  endif()
  list(FIND _pp_rungs ${_rname} _rung)
  if(_rung LESS 0)
    message(FATAL_ERROR "${_err} unknown rung '${_rname}' (known: ${_pp_rungs_text})")
  endif()
  if(_lights GREATER 3)
    message(FATAL_ERROR "${_err} at most 3 lights (kMaxPerPixelLights), not ${_lights}")
  endif()
  string(REPLACE "," ";" _kl "${_kinds}")
  list(LENGTH _kl _nk)
  if(NOT _nk EQUAL _lights)
    message(FATAL_ERROR "${_err} L${_lights} needs ${_lights} light kinds in [] (p positional, d directional), got '${_kinds}'")
  endif()
  set(_mask 0)
  set(_i 0)
  foreach(_k IN LISTS _kl)
    if(_k STREQUAL "p")
      math(EXPR _mask "${_mask} | (1 << ${_i})")
    elseif(NOT _k STREQUAL "d")
      message(FATAL_ERROR "${_err} light kind '${_k}' is neither p (positional) nor d (directional)")
    endif()
    math(EXPR _i "${_i} + 1")
  endforeach()
  set(_feat 0)
  if(NOT _fnames STREQUAL "-")
    string(REPLACE "+" ";" _fl "${_fnames}")
    list(LENGTH _fl _nf)
    string(REGEX MATCHALL "\\+" _plus "${_fnames}")
    list(LENGTH _plus _np)
    math(EXPR _np "${_np} + 1")
    if(NOT _nf EQUAL _np)
      message(FATAL_ERROR "${_err} empty feature name in '${_fnames}'")
    endif()
    foreach(_f IN LISTS _fl)
      list(FIND _pp_features "${_f}" _bit)
      if(_bit LESS 0)
        message(FATAL_ERROR "${_err} unknown feature '${_f}' (known: ${_pp_features_text}, or - for none)")
      endif()
      math(EXPR _has "(${_feat} >> ${_bit}) & 1")
      if(_has)
        message(FATAL_ERROR "${_err} feature '${_f}' given twice")
      endif()
      math(EXPR _feat "${_feat} | (1 << ${_bit})")
    endforeach()
  endif()
  # canonical() of variant.h, rule by rule in the same order.
  set(_cr ${_rung})
  set(_cf ${_feat})
  if(_path EQUAL 0 OR _path EQUAL 3)
    set(_cr 0)
  endif()
  if(_path EQUAL 0)
    math(EXPR _cf "${_cf} & (64 | 8 | 4)")    # tex, sep, spec
  endif()
  if(_path EQUAL 3)
    math(EXPR _cf "${_cf} | 256")             # ppatt
  endif()
  if(_path EQUAL 1)
    math(EXPR _cf "${_cf} & ~256")
  endif()
  if(_mask EQUAL 0)
    math(EXPR _cf "${_cf} & ~(1 | 2 | 256)")  # spot, att, ppatt
  endif()
  math(EXPR _spec "${_cf} & 4")
  if(_spec EQUAL 0)
    math(EXPR _cf "${_cf} & ~8")              # sep
  endif()
  if(NOT _cr EQUAL _rung OR NOT _cf EQUAL _feat)
    _pp_format_key(_canon ${_path} ${_cr} ${_lights} ${_mask} ${_cf})
    message(FATAL_ERROR "${_err} not in canonical form (features that cannot matter for it are set, or a rung on a path that has none): write '${_canon}'")
  endif()
  if(_path EQUAL 2 AND (_rung EQUAL 3 OR _rung EQUAL 4) AND NOT _pp_tm_int)
    message(FATAL_ERROR "${_err} the texel-matrix path has no integer-rung kernel in this checkout (integer_rungs.h)")
  endif()
  math(EXPR _code "${_path} | (${_rung} << 2) | (${_lights} << 5) | (${_mask} << 7) | (${_feat} << 10)"
       OUTPUT_FORMAT HEXADECIMAL)
  set(${out} ${_code} PARENT_SCOPE)
endfunction()

# PIXLIT_KERNEL_PARTS: translation units per ISA that the compiled kernels are split over
# (kernel_part.h), so that a build with -jN compiles them in parallel. The library's code is
# the same but for a few duplicated, unreferenced helpers per extra part (test hooks, the
# non-inline fetch helpers: dropped by --gc-sections); 1 keeps one TU per ISA.
set(PIXLIT_KERNEL_PARTS 2 CACHE STRING "Translation units per ISA for the per-pixel kernels (1 to 4)")
if(NOT PIXLIT_KERNEL_PARTS MATCHES "^[1-4]$")
  message(FATAL_ERROR "PIXLIT_KERNEL_PARTS: '${PIXLIT_KERNEL_PARTS}' is not 1, 2, 3 or 4")
endif()
# PIXLIT_PP_PAIRED_LANES: the ISAs (of sse2 avx2 neon) whose per-pixel kernels run paired
# lanes, blocks of twice the ISA's width as two independent halves (platform simd_pair.h):
# a block's ~200-cycle dependency chain leaves a wide core idle, two chains overlap. Same
# bytes either way (the fixed-point rungs' golden CRCs, the float rungs' same IEEE ops per
# lane). Default: the ISAs measured faster (docs/per-pixel.md "Fifth session: paired lanes":
# 1.05-1.52x per rung on the AVX2 host, AVX2 and SSE2); neon is tested (qemu) but not timed,
# so it is opt-in. The scalar kernel (bare metal, footprint) keeps single lanes.
set(PIXLIT_PP_PAIRED_LANES "sse2;avx2" CACHE STRING
    "ISAs whose per-pixel kernels use paired lanes (any of sse2 avx2 neon; empty for none)")
foreach(_isa IN LISTS PIXLIT_PP_PAIRED_LANES)
  if(NOT _isa MATCHES "^(sse2|avx2|neon)$")
    message(FATAL_ERROR "PIXLIT_PP_PAIRED_LANES: '${_isa}' is not sse2, avx2 or neon")
  endif()
endforeach()
set(_pp_header "// Generated by lighting/src/perpixel/sources.cmake from PIXLIT_VARIANTS=${PIXLIT_VARIANTS}\n")
string(APPEND _pp_header "#define PIXLIT_KERNEL_PARTS ${PIXLIT_KERNEL_PARTS}\n")
foreach(_isa sse2 avx2 neon)
  string(TOUPPER ${_isa} _upper)
  if(_isa IN_LIST PIXLIT_PP_PAIRED_LANES)
    string(APPEND _pp_header "#define PIXLIT_PP_PAIRED_${_upper} 1\n")
  else()
    string(APPEND _pp_header "#define PIXLIT_PP_PAIRED_${_upper} 0\n")
  endif()
endforeach()
foreach(_set IN LISTS _pp_sets)
  string(TOUPPER ${_set} _upper)
  if("all" IN_LIST PIXLIT_VARIANTS OR _set IN_LIST PIXLIT_VARIANTS)
    string(APPEND _pp_header "#define PIXLIT_PERPIXEL_SET_${_upper} 1\n")
  else()
    string(APPEND _pp_header "#define PIXLIT_PERPIXEL_SET_${_upper} 0\n")
  endif()
endforeach()
# Single keys: X(code, "text") per key; variant_list.h adds them and checks each text against
# the code with the C++ parser.
set(_pp_keys "")
foreach(_item IN LISTS PIXLIT_VARIANTS)
  if(_item STREQUAL "all" OR _item IN_LIST _pp_sets)
    continue()
  endif()
  if(NOT _item MATCHES "/")
    message(FATAL_ERROR "PIXLIT_VARIANTS: unknown set '${_item}' (known: all ${_pp_sets_text}, or a variant key such as texel_matrix/float_exact/L1[d]/spec+nm+ss)")
  endif()
  _pp_parse_key(_code "${_item}")
  string(APPEND _pp_keys " X(${_code}u, \"${_item}\")")
endforeach()
string(APPEND _pp_header "#define PIXLIT_PERPIXEL_KEYS(X)${_pp_keys}\n")
# Keys that use every name the parser knows, parsed here on every configure and checked by the
# compiler against parse_variant_key() (variant_list.h), whatever PIXLIT_VARIANTS holds. They
# are not compiled as kernels.
set(_pp_self "")
foreach(_item "per_vertex/float_exact/L0[]/-"
              "surface_local/float_fast/L2[p,d]/spot+att+spec+sep+lv+nm+tex+ss"
              "texel_matrix/cube_map/L3[d,p,p]/att+spec+ppatt"
              "reference/float_exact/L1[p]/ppatt"
              "surface_local/combiner_newton/L1[d]/nm"
              "surface_local/register_combiners/L1[d]/ss"
              "texel_matrix/none/L1[d]/spec+sep")
  _pp_parse_key(_code "${_item}")
  string(APPEND _pp_self " X(${_code}u, \"${_item}\")")
endforeach()
string(APPEND _pp_header "#define PIXLIT_PERPIXEL_SELFTEST_KEYS(X)${_pp_self}\n")
set(_pp_gen_dir ${PROJECT_BINARY_DIR}/generated/perpixel)
file(MAKE_DIRECTORY ${_pp_gen_dir})
set(_pp_gen ${_pp_gen_dir}/pixlit_perpixel_variants.h)
# file(CONFIGURE) rewrites only on change, so that reconfiguring does not recompile every
# kernel (@ONLY: the texts hold no @VAR@).
file(CONFIGURE OUTPUT ${_pp_gen} CONTENT "${_pp_header}" @ONLY)
target_include_directories(pixlit_lighting PRIVATE ${_pp_gen_dir})

target_sources(pixlit_lighting PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/cube_map.cpp
  ${CMAKE_CURRENT_LIST_DIR}/variant.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render.cpp
)
# Part 0 of each ISA is kernel_<isa>.cpp itself; part N a generated file that includes it.
math(EXPR _pp_last_part "${PIXLIT_KERNEL_PARTS} - 1")
foreach(_isa scalar sse2 avx2 avx512 neon)
  pixlit_isa_source(pixlit_lighting ${_isa} ${CMAKE_CURRENT_LIST_DIR}/kernel_${_isa}.cpp)
  if(_pp_last_part GREATER 0)
    foreach(_part RANGE 1 ${_pp_last_part})
      set(_pp_part_src ${_pp_gen_dir}/kernel_${_isa}_p${_part}.cpp)
      set(_pp_part_text "// Generated by lighting/src/perpixel/sources.cmake: part ${_part} of the ${_isa} kernels (kernel_part.h).\n#define PIXLIT_KERNEL_PART ${_part}\n#include \"${CMAKE_CURRENT_LIST_DIR}/kernel_${_isa}.cpp\"\n")
      file(CONFIGURE OUTPUT ${_pp_part_src} CONTENT "${_pp_part_text}" @ONLY)
      pixlit_isa_source(pixlit_lighting ${_isa} ${_pp_part_src})
    endforeach()
  endif()
endforeach()
