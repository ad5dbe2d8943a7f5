// Splitting a mesh's triangle list into chunks whose distinct vertices fit a small vertex
// scratch, for the renderers that light vertices into caller memory smaller than the mesh
// (gl::render_gouraud, lighting::render). Internal to the lighting library.
//
// A chunk is at most kChunkTriangles triangles in mesh order, with their vertices renumbered
// into slots 0..slots-1. The raster draws triangles in order and each one's pixels depend only
// on its own vertices, so drawing the chunks one after another gives the bytes of one draw of
// the whole mesh (tests compare them). A vertex shared by two chunks is lit twice.
#ifndef PIXLIT_LIGHTING_TRIANGLE_CHUNKS_H
#define PIXLIT_LIGHTING_TRIANGLE_CHUNKS_H

#include <cstdint>

#include "pixlit/core/mesh.h"
#include "pixlit/core/status.h"
#include "pixlit/raster/raster.h"

namespace pixlit::lighting_detail {

// 32 triangles: the chunk's bookkeeping (slot table and local indices) is 576 bytes of stack,
// and a chunk is still large enough that the raster's per-draw cost stays small beside it.
constexpr std::uint32_t kChunkTriangles = 32;
constexpr std::uint32_t kChunkSlots = 3 * kChunkTriangles;
static_assert(kChunkSlots <= 0xFFFFu, "local indices are u16");

struct TriangleChunk {
    std::uint32_t vertex_of_slot[kChunkSlots];   // mesh vertex of each slot
    std::uint16_t indices[3 * kChunkTriangles];  // the chunk's triangles, in slots
    std::uint32_t slots = 0;
    std::uint32_t triangles = 0;
};

// Fills `c` with the triangles from *next_triangle on, using at most slots_max slots
// (clamped to kChunkSlots), and advances *next_triangle past them. Returns false when no
// triangle was added: none is left, or the next one needs more than slots_max slots (only
// possible with slots_max < 3). mesh must have passed validate() (indices in range).
inline bool next_chunk(const Mesh& mesh, std::uint32_t slots_max, std::uint32_t* next_triangle,
                       TriangleChunk* c) noexcept {
    if (slots_max > kChunkSlots) slots_max = kChunkSlots;
    const std::uint32_t triangles = mesh.index_count / 3u;
    std::uint32_t t = *next_triangle;
    c->slots = 0;
    c->triangles = 0;
    while (t < triangles && c->triangles < kChunkTriangles) {
        std::uint32_t slot[3];
        std::uint32_t used = c->slots;   // slots taken including this triangle's new ones
        bool fits = true;
        for (std::uint32_t k = 0; k < 3 && fits; ++k) {
            const std::uint32_t v = mesh.index(3u * t + k);
            std::uint32_t s = used;
            for (std::uint32_t j = used; j-- > 0;)   // newest first: neighbours share vertices
                if (c->vertex_of_slot[j] == v) {
                    s = j;
                    break;
                }
            if (s == used) {
                if (used == slots_max) fits = false;
                else c->vertex_of_slot[used++] = v;
            }
            slot[k] = s;
        }
        if (!fits) break;   // the next chunk starts with this triangle
        for (std::uint32_t k = 0; k < 3; ++k)
            c->indices[3u * c->triangles + k] = static_cast<std::uint16_t>(slot[k]);
        c->slots = used;
        ++c->triangles;
        ++t;
    }
    *next_triangle = t;
    return c->triangles > 0;
}

// The chunked draw of a mesh: per chunk, light(mesh vertex, slot) for each slot, then
// draw(call) with call's vertex count and u16 indices set to the chunk's. Stops at the first
// status that is not ok; buffer_too_small if a triangle needs more than slots_max slots.
template <class Light, class Draw>
Status draw_in_chunks(const Mesh& mesh, std::uint32_t slots_max, raster::DrawCall call, Light light, Draw draw) {
    TriangleChunk chunk;
    call.indices.indices = chunk.indices;
    call.indices.type = raster::IndexType::u16;
    const std::uint32_t triangles = mesh.index_count / 3u;
    std::uint32_t t = 0;
    while (t < triangles) {
        if (!next_chunk(mesh, slots_max, &t, &chunk)) return Status::buffer_too_small;
        for (std::uint32_t s = 0; s < chunk.slots; ++s) light(chunk.vertex_of_slot[s], s);
        call.vertices.vertex_count = static_cast<std::int32_t>(chunk.slots);
        call.indices.count = static_cast<std::int32_t>(3u * chunk.triangles);
        const Status st = draw(static_cast<const raster::DrawCall&>(call));
        if (st != Status::ok) return st;
    }
    return Status::ok;
}

}  // namespace pixlit::lighting_detail

#endif
