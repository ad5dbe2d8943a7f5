// The demo scene and the benchmark's full-screen quads, built on the host into owned storage
// (the library itself only ever sees views over it).
#ifndef PIXLIT_DEMO_SCENE_H
#define PIXLIT_DEMO_SCENE_H

#include <cstdint>
#include <vector>

#include "pixlit/core/mesh.h"
#include "pixlit/core/texture.h"
#include "pixlit/lighting/render.h"

namespace demo {

struct OwnedMesh {
    std::vector<float> positions, normals, uvs, tangents;
    std::vector<std::uint32_t> indices;
    pixlit::Mesh mesh;
};

struct OwnedTexture {
    std::vector<std::uint32_t> texels;   // RGBA8: bytes R, G, B, A in memory order
    std::int32_t width = 0, height = 0;
    pixlit::TextureView view() const;
};

struct OwnedScene {
    std::vector<OwnedMesh> meshes;
    std::vector<OwnedTexture> textures;
    // Box-filtered mip chains of the textures (build_demo_scene fills them; the objects point
    // at them, for TexFilter::trilinear).
    std::vector<std::vector<std::uint32_t>> mip_memory;
    std::vector<pixlit::MipChain> mips;
    std::vector<pixlit::lighting::SceneObject> objects;
    std::vector<pixlit::lighting::SceneLight> lights;
    pixlit::lighting::Scene scene;
};

// Brick normal map (tangent space, n * 0.5 + 0.5) and brick colours, size x size texels,
// 8 courses of 4 bricks per tile.
OwnedTexture brick_normal_map(std::int32_t size);
OwnedTexture brick_colors(std::int32_t size);

// The seed's scene: a normal-mapped torus, a sphere, a brick floor and a non-uniformly
// scaled ellipsoid, lit by a spot light, an attenuated positional light and a directional
// light; local viewer, separate specular. Built for a width x height view.
void build_demo_scene(OwnedScene& s, std::int32_t width, std::int32_t height);

// The benchmark quads: a quad filling the view, brick normal map 256x256 tiled 3x2, material
// ambient (0.3, 0.25, 0.2), diffuse (0.75, 0.45, 0.35), specular 0.5, shininess 24, global
// ambient 0.1. dir: one directional light, infinite viewer (specular off: diffuse only).
// spot: two attenuated positional lights, one a spot (cutoff 35, exponent 6), local viewer,
// separate specular.
enum class QuadScene { dir, dir_diffuse_only, spot };
void build_quad_scene(OwnedScene& s, QuadScene which, std::int32_t width, std::int32_t height);

}  // namespace demo

#endif
