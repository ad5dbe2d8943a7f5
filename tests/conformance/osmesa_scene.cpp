#include "osmesa_scene.h"

#include <GL/osmesa.h>
#include <GL/gl.h>

#include <cstring>

namespace pixlit::test {

namespace {

void material(GLenum face, const gl::Material& m) {
    glMaterialfv(face, GL_EMISSION, &m.emission.x);
    glMaterialfv(face, GL_AMBIENT, &m.ambient.x);
    glMaterialfv(face, GL_DIFFUSE, &m.diffuse.x);
    glMaterialfv(face, GL_SPECULAR, &m.specular.x);
    glMaterialf(face, GL_SHININESS, m.shininess);
}

}  // namespace

bool render_mesa(const MesaScene& sc, std::vector<std::uint8_t>* rgba, std::string* renderer) {
    // One context for the whole test run: creating one costs more than a scene.
    static OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    static std::vector<std::uint8_t> buf;
    if (ctx == nullptr) return false;
    buf.assign(static_cast<std::size_t>(sc.width * sc.height * 4), 0);
    if (!OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, sc.width, sc.height)) return false;
    if (renderer != nullptr) *renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    glViewport(0, 0, sc.width, sc.height);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DITHER);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(&sc.transforms.projection[0][0]);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();  // light positions are given in eye space
    const gl::LightingState& s = sc.lighting;
    glEnable(GL_LIGHTING);
    for (int i = 0; i < gl::kMaxLights; ++i) {
        const gl::Light& l = s.light[i];
        const GLenum id = static_cast<GLenum>(GL_LIGHT0 + i);
        if (!l.enabled) {
            glDisable(id);
            continue;
        }
        glEnable(id);
        glLightfv(id, GL_AMBIENT, &l.ambient.x);
        glLightfv(id, GL_DIFFUSE, &l.diffuse.x);
        glLightfv(id, GL_SPECULAR, &l.specular.x);
        glLightfv(id, GL_POSITION, &l.position_eye.x);
        glLightfv(id, GL_SPOT_DIRECTION, &l.spot_direction_eye.x);
        glLightf(id, GL_SPOT_EXPONENT, l.spot_exponent);
        glLightf(id, GL_SPOT_CUTOFF, l.spot_cutoff);
        glLightf(id, GL_CONSTANT_ATTENUATION, l.constant_attenuation);
        glLightf(id, GL_LINEAR_ATTENUATION, l.linear_attenuation);
        glLightf(id, GL_QUADRATIC_ATTENUATION, l.quadratic_attenuation);
    }
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, &s.model.ambient.x);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, s.model.local_viewer ? 1 : 0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, s.model.two_side ? 1 : 0);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL,
                  s.model.color_control == gl::ColorControl::separate_specular_color ? GL_SEPARATE_SPECULAR_COLOR
                                                                                     : GL_SINGLE_COLOR);
    material(GL_FRONT, s.front);
    material(GL_BACK, s.back);
    if (sc.transforms.normals.normalize) glEnable(GL_NORMALIZE); else glDisable(GL_NORMALIZE);
    if (sc.transforms.normals.rescale) glEnable(GL_RESCALE_NORMAL); else glDisable(GL_RESCALE_NORMAL);
    glLoadMatrixf(&sc.transforms.modelview[0][0]);
    const Mesh& m = *sc.mesh;
    glBegin(GL_TRIANGLES);
    for (std::uint32_t k = 0; k < m.index_count; ++k) {
        const std::uint32_t v = m.index(k);
        glNormal3fv(m.normals + 3u * v);
        glVertex3fv(m.positions + 3u * v);
    }
    glEnd();
    glFinish();
    rgba->resize(buf.size());
    const std::size_t row = static_cast<std::size_t>(sc.width) * 4u;
    for (int y = 0; y < sc.height; ++y)  // OSMesa's row 0 is the bottom
        std::memcpy(rgba->data() + static_cast<std::size_t>(y) * row,
                    buf.data() + static_cast<std::size_t>(sc.height - 1 - y) * row, row);
    return true;
}

}  // namespace pixlit::test
