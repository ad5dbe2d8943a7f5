// Renders a pixlit scene description with Mesa's fixed-function GL (OSMesa, offscreen) so that
// the conformance test can compare the two. Only this file sees the GL headers.
#ifndef PIXLIT_TESTS_OSMESA_SCENE_H
#define PIXLIT_TESTS_OSMESA_SCENE_H

#include <cstdint>
#include <string>
#include <vector>

#include "pixlit/core/mesh.h"
#include "pixlit/lighting/gl_lighting.h"
#include "pixlit/lighting/transform.h"

namespace pixlit::test {

struct MesaScene {
    const Mesh* mesh = nullptr;
    gl::Transforms transforms;   // modelview, projection, normal options; viewport = whole image
    gl::LightingState lighting;  // light positions and spot directions in eye space
    int width = 0, height = 0;
};

// RGBA8 rows top-down (row 0 = top, as pixlit's views), background (0,0,0,0). False if no
// OSMesa context could be made. renderer: GL_RENDERER string.
bool render_mesa(const MesaScene& scene, std::vector<std::uint8_t>* rgba, std::string* renderer);

}  // namespace pixlit::test

#endif
