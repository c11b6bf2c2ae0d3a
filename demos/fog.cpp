// glshim-fog: fog, blending and the stencil buffer (the Red Book's chapters 6
// and 10) on the models of the other demos:
//
//   house        the house of glshim-views in a village street, in GL_LINEAR
//                fog (per fragment: GL_FOG_HINT left at GL_DONT_CARE), lit by
//                a low sun; its windows are translucent panes over lit rooms,
//                blended (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) after the
//                opaque scene with the depth mask off, far houses first
//   fog-modes    the same street in GL_LINEAR, GL_EXP and GL_EXP2 fog side by side
//   reflection   the lit subdivided spheres of glshim-sphere above a
//                checkered floor, with their mirror images drawn through the
//                stencil buffer: the floor into the stencil (GL_REPLACE 1, no
//                colour, no depth), the spheres mirrored by glScalef(1,-1,1)
//                where the stencil is 1, the floor blended over them, then the
//                spheres themselves (an 8-bit stencil buffer is requested)
//
// Options: --fog linear|exp|exp2 (the house mode), --density D, --alpha A (the
// floor's opacity in the reflection).  Keys: F next fog mode, +/- density or
// floor opacity, S stencil on/off in the reflection (off: the mirror images
// spill past the floor's edge).
//
// Everything is a triangle or a polygon of one colour, so no implementation's
// choice of how to split a clipped quad shows in the image.
#include <GL/gl.h>
#include <GL/glu.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/demo_app.h"
#include "common/geometry.h"
#include "common/models.h"
#include "common/overlay.h"

namespace {

using namespace glshim_demo;

constexpr float kPi = 3.14159265358979f;

// ------------------------------------------------------------------ the street
const Rgb kFogColor{0.56f, 0.6f, 0.68f};

struct Placement {
    float x, z, yaw;  // the house's origin on the ground, its turn about y (degrees)
};

// Houses along both sides of a road running down -z from the viewer; the
// first is the near one, on the right.
const Placement kHouses[] = {
    {4.3f, -1.5f, -28.0f}, {-4.8f, -7.0f, 30.0f}, {4.9f, -14.0f, -22.0f},
    {-5.0f, -21.0f, 26.0f}, {5.2f, -29.0f, -18.0f}, {-5.3f, -37.0f, 22.0f},
};

struct Tree {
    float x, z, h;
};
const Tree kTrees[] = {
    {-3.6f, -1.5f, 3.4f}, {7.6f, -6.5f, 4.0f}, {-8.0f, -12.5f, 3.6f}, {2.9f, -19.5f, 3.8f},
    {8.4f, -23.5f, 4.2f}, {-2.9f, -28.0f, 3.5f}, {-8.5f, -31.0f, 4.0f}, {2.8f, -40.0f, 4.0f},
};

// The lit windows behind the panes of make_house() (common/models.cpp): the
// front ones at x = -1.3 and 1.3 in the plane z = 1.63 (the wall is at 1.6,
// the pane's outside at 1.66), the side ones in x = +-2.03.
struct Window {
    glm::vec3 center;
    glm::vec3 along;  // half the width, in the wall's plane
};
const Window kWindows[] = {
    {{-1.3f, 1.4f, 1.63f}, {0.35f, 0, 0}},
    {{1.3f, 1.4f, 1.63f}, {0.35f, 0, 0}},
    {{2.03f, 1.4f, 0.0f}, {0, 0, -0.55f}},
    {{-2.03f, 1.4f, 0.0f}, {0, 0, 0.55f}},
};

void vertex(const glm::vec3& p) { glVertex3f(p.x, p.y, p.z); }

// A quad as two triangles (so its split is ours to choose).
void quad_tris(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec3& d) {
    vertex(a);
    vertex(b);
    vertex(c);
    vertex(a);
    vertex(c);
    vertex(d);
}

// The ground in the plane y = 0 from x0 to x1 and z0 to z1 as nx x nz cells of
// two triangles, normal +y.
void ground_tris(float x0, float x1, float z0, float z1, int nx, int nz) {
    glNormal3f(0, 1, 0);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < nz; ++j) {
            const float xa = x0 + (x1 - x0) * float(i) / float(nx), xb = x0 + (x1 - x0) * float(i + 1) / float(nx);
            const float za = z0 + (z1 - z0) * float(j) / float(nz), zb = z0 + (z1 - z0) * float(j + 1) / float(nz);
            quad_tris({xa, 0, zb}, {xb, 0, zb}, {xb, 0, za}, {xa, 0, za});
        }
    glEnd();
}

// A cone of radius r and height h on the ground (smooth normals), as triangles.
void cone_tris(float r, float y0, float h, int sides) {
    const float slope = r / h;  // the normal leans up by this much
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < sides; ++i) {
        const float a0 = 2 * kPi * float(i) / float(sides), a1 = 2 * kPi * float(i + 1) / float(sides);
        const float am = (a0 + a1) / 2;
        const float k = 1.0f / std::sqrt(1 + slope * slope);
        glNormal3f(std::cos(am) * k, slope * k, std::sin(am) * k);
        glVertex3f(0, y0 + h, 0);
        glNormal3f(std::cos(a1) * k, slope * k, std::sin(a1) * k);
        glVertex3f(r * std::cos(a1), y0, r * std::sin(a1));
        glNormal3f(std::cos(a0) * k, slope * k, std::sin(a0) * k);
        glVertex3f(r * std::cos(a0), y0, r * std::sin(a0));
    }
    glEnd();
}

// A closed prism of `sides` faces, radius r, from y0 to y1, as triangles.
void trunk_tris(float r, float y0, float y1, int sides) {
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < sides; ++i) {
        const float a0 = 2 * kPi * float(i) / float(sides), a1 = 2 * kPi * float(i + 1) / float(sides);
        const float am = (a0 + a1) / 2;
        glNormal3f(std::cos(am), 0, std::sin(am));
        const glm::vec3 p0(r * std::cos(a0), 0, r * std::sin(a0)), p1(r * std::cos(a1), 0, r * std::sin(a1));
        quad_tris(p0 + glm::vec3(0, y0, 0), p0 + glm::vec3(0, y1, 0), p1 + glm::vec3(0, y1, 0),
                  p1 + glm::vec3(0, y0, 0));
    }
    glEnd();
}

void faces(const Model& m, bool glass) {
    for (const Face& f : m.faces) {
        if ((f.part == kPartGlass) != glass) continue;
        if (!glass) glColor3f(f.color.r, f.color.g, f.color.b);
        glNormal3f(f.normal.x, f.normal.y, f.normal.z);
        glBegin(GL_POLYGON);
        for (const auto& p : f.v) vertex(p);
        glEnd();
    }
}

// The rooms seen through the panes: an unlit warm glow, brighter at the sill,
// and the window's cross of dark glazing bars in front of it.
void lit_rooms() {
    glDisable(GL_LIGHTING);
    glBegin(GL_TRIANGLES);
    for (const Window& w : kWindows) {
        const glm::vec3 up(0, 0.4f, 0);
        const glm::vec3 a = w.center - w.along - up, b = w.center + w.along - up, c = w.center + w.along + up,
                        d = w.center - w.along + up;
        glColor3f(1.0f, 0.86f, 0.5f);
        vertex(a);
        vertex(b);
        glColor3f(0.95f, 0.55f, 0.2f);
        vertex(c);
        glColor3f(1.0f, 0.86f, 0.5f);
        vertex(a);
        glColor3f(0.95f, 0.55f, 0.2f);
        vertex(c);
        vertex(d);
    }
    glEnd();
    glEnable(GL_LIGHTING);
    // Glazing bars: thin slabs between the glow and the pane (one colour,
    // the normal of the wall).
    glColor3f(0.28f, 0.2f, 0.14f);
    glBegin(GL_TRIANGLES);
    for (const Window& w : kWindows) {
        const glm::vec3 side = glm::normalize(w.along);
        const glm::vec3 out = glm::cross(side, glm::vec3(0, 1, 0));  // the wall's outward normal
        const glm::vec3 c = w.center + out * 0.015f;
        glNormal3f(out.x, out.y, out.z);
        const glm::vec3 bx = side * 0.035f, by(0, 0.035f, 0), up(0, 0.4f, 0);
        quad_tris(c - w.along - by, c + w.along - by, c + w.along + by, c - w.along + by);  // transom
        quad_tris(c - bx - up, c + bx - up, c + bx + up, c - bx + up);                      // mullion
    }
    glEnd();
}

struct FogSetting {
    GLenum mode;
    float density;  // GL_EXP, GL_EXP2
    float start, end;  // GL_LINEAR
};

const char* fog_name(GLenum m) { return m == GL_LINEAR ? "GL_LINEAR" : m == GL_EXP ? "GL_EXP" : "GL_EXP2"; }

std::string fog_label(const FogSetting& f) {
    char buf[96];
    if (f.mode == GL_LINEAR) std::snprintf(buf, sizeof buf, "GL_LINEAR fog, start %g, end %g", f.start, f.end);
    else std::snprintf(buf, sizeof buf, "%s fog, density %g", fog_name(f.mode), f.density);
    return buf;
}

void street(const Rect& r, const View& view, const FogSetting& fog) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(42.0, r.aspect(), 1.0, 90.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    const glm::vec3 centre(0.8f, 1.8f, -4.0f);
    const float dist = 14.5f / view.zoom;
    gluLookAt(centre.x - 1.2f, centre.y + 0.8f, centre.z + dist, centre.x, centre.y, centre.z, 0, 1, 0);
    glTranslatef(centre.x, centre.y, centre.z);
    glRotatef(view.pitch, 1, 0, 0);
    glRotatef(view.yaw, 0, 1, 0);
    glTranslatef(-centre.x, -centre.y, -centre.z);

    // A low sun from the left (a directional light: one colour per flat face)
    // and the grey light of a foggy day.
    const GLfloat sun[4] = {-0.55f, 0.6f, 0.58f, 0}, sun_color[4] = {0.72f, 0.68f, 0.6f, 1},
                  ambient[4] = {0.38f, 0.4f, 0.46f, 1}, none[4] = {0, 0, 0, 1}, white[4] = {1, 1, 1, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, sun);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, sun_color);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightfv(GL_LIGHT0, GL_AMBIENT, none);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glMaterialfv(GL_FRONT, GL_SPECULAR, none);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glShadeModel(GL_SMOOTH);

    const GLfloat fog_color[4] = {kFogColor.r, kFogColor.g, kFogColor.b, 1};
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GLint(fog.mode));
    glFogfv(GL_FOG_COLOR, fog_color);
    glFogf(GL_FOG_DENSITY, fog.density);
    glFogf(GL_FOG_START, fog.start);
    glFogf(GL_FOG_END, fog.end);

    // The ground: meadow on both sides of a road (side by side, never on top
    // of each other, so nothing fights in the depth buffer).
    const float z_near = 16.0f, z_far = -80.0f;
    glColor3f(0.36f, 0.44f, 0.3f);
    ground_tris(-60.0f, -1.7f, z_far, z_near, 6, 12);
    ground_tris(1.7f, 60.0f, z_far, z_near, 6, 12);
    glColor3f(0.42f, 0.41f, 0.4f);
    ground_tris(-1.7f, 1.7f, z_far, z_near, 1, 24);

    for (const Tree& t : kTrees) {
        glPushMatrix();
        glTranslatef(t.x, 0, t.z);
        glColor3f(0.36f, 0.25f, 0.16f);
        trunk_tris(0.13f, 0, t.h * 0.3f, 6);
        glColor3f(0.2f, 0.36f, 0.22f);
        cone_tris(t.h * 0.28f, t.h * 0.22f, t.h * 0.78f, 12);
        glPopMatrix();
    }

    static const Model house = make_house();
    for (const Placement& p : kHouses) {
        glPushMatrix();
        glTranslatef(p.x, 0, p.z);
        glRotatef(p.yaw, 0, 1, 0);
        faces(house, false);
        lit_rooms();
        glPopMatrix();
    }

    // The panes: blended over what is behind them, after every opaque
    // surface, farthest house first, without writing depth (a pane must not
    // hide another pane behind it). Back faces are culled, so only the
    // outside of each pane is drawn; a shiny glass.
    const GLfloat glass_spec[4] = {0.35f, 0.35f, 0.35f, 1};
    glMaterialfv(GL_FRONT, GL_SPECULAR, glass_spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 24.0f);
    // The destination alpha stays 1 (an opaque image: the PNG's alpha).
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glColor4f(0.3f, 0.45f, 0.62f, 0.3f);
    for (int i = int(sizeof kHouses / sizeof kHouses[0]) - 1; i >= 0; --i) {
        const Placement& p = kHouses[i];
        glPushMatrix();
        glTranslatef(p.x, 0, p.z);
        glRotatef(p.yaw, 0, 1, 0);
        faces(house, true);
        glPopMatrix();
    }
    glDepthMask(GL_TRUE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_BLEND);
    glMaterialfv(GL_FRONT, GL_SPECULAR, none);

    glDisable(GL_FOG);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_CULL_FACE);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
}

// ------------------------------------------------------------------ the mirror
struct Ball {
    glm::vec3 centre;
    float radius;
    GLfloat ambient[4], diffuse[4];
};
const Ball kBalls[] = {
    {{-0.45f, 1.2f, -0.2f}, 1.0f, {0.6f, 0.25f, 0.15f, 1}, {0.85f, 0.3f, 0.15f, 1}},
    {{1.45f, 0.5f, 1.05f}, 0.42f, {0.15f, 0.25f, 0.55f, 1}, {0.2f, 0.4f, 0.9f, 1}},
};
constexpr float kFloorHalf = 2.4f;
constexpr int kFloorTiles = 8;

void balls(int level) {
    const GLfloat spec[4] = {0.9f, 0.9f, 0.9f, 1};
    for (const Ball& b : kBalls) {
        glMaterialfv(GL_FRONT, GL_AMBIENT, b.ambient);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, b.diffuse);
        glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
        glMaterialf(GL_FRONT, GL_SHININESS, 60.0f);
        glPushMatrix();
        glTranslatef(b.centre.x, b.centre.y, b.centre.z);
        glScalef(b.radius, b.radius, b.radius);  // the normals scale too: GL_NORMALIZE is on
        tetra_sphere(level, SphereNormals::Vertex);
        glPopMatrix();
    }
}

// The checkered floor in y = 0, as triangles, lit, with alpha `alpha`.
void floor_tiles(float alpha) {
    const float step = 2 * kFloorHalf / float(kFloorTiles);
    glNormal3f(0, 1, 0);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < kFloorTiles; ++i)
        for (int j = 0; j < kFloorTiles; ++j) {
            if ((i + j) % 2) glColor4f(0.56f, 0.55f, 0.52f, alpha);
            else glColor4f(0.1f, 0.13f, 0.24f, alpha);
            const float x0 = -kFloorHalf + step * float(i), z0 = -kFloorHalf + step * float(j);
            quad_tris({x0, 0, z0 + step}, {x0 + step, 0, z0 + step}, {x0 + step, 0, z0}, {x0, 0, z0});
        }
    glEnd();
}

// The floor's edge: a slab 0.16 deep under it (its four sides only).
void floor_edge() {
    const float h = kFloorHalf, d = 0.16f;
    glColor3f(0.42f, 0.3f, 0.2f);
    glBegin(GL_TRIANGLES);
    for (int s = 0; s < 4; ++s) {
        const float a = float(s) * kPi / 2;
        const glm::vec3 n(std::sin(a), 0, std::cos(a)), t(std::cos(a), 0, -std::sin(a));
        glNormal3f(n.x, n.y, n.z);
        const glm::vec3 c = n * h;
        quad_tris(c - t * h + glm::vec3(0, -d, 0), c + t * h + glm::vec3(0, -d, 0), c + t * h, c - t * h);
    }
    glEnd();
}

void mirror(const Rect& r, const View& view, bool stencil, float alpha, int level) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(34.0, r.aspect(), 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    const float d = 9.0f / view.zoom;
    gluLookAt(0, d * 0.5f, d, 0, 0.45f, 0, 0, 1, 0);
    glRotatef(view.pitch, 1, 0, 0);
    glRotatef(view.yaw - 18.0f, 0, 1, 0);

    const GLfloat light[4] = {-2.6f, 4.8f, 3.2f, 1}, white[4] = {1, 1, 1, 1}, dim[4] = {0.1f, 0.1f, 0.1f, 1},
                  model_ambient[4] = {0.2f, 0.2f, 0.2f, 1}, none[4] = {0, 0, 0, 1};
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightfv(GL_LIGHT0, GL_AMBIENT, dim);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glShadeModel(GL_SMOOTH);

    // 1. The floor into the stencil buffer only: 1 where it covers.
    if (stencil) {
        glEnable(GL_STENCIL_TEST);
        glStencilFunc(GL_ALWAYS, 1, 0xFF);
        glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        glDepthMask(GL_FALSE);
        glDisable(GL_LIGHTING);
        floor_tiles(1);
        glEnable(GL_LIGHTING);
        glDepthMask(GL_TRUE);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        // 2. The mirror images where the stencil is 1.
        glStencilFunc(GL_EQUAL, 1, 0xFF);
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    }
    glPushMatrix();
    glScalef(1, -1, 1);  // the mirror y = 0; it turns the winding over
    glFrontFace(GL_CW);
    glLightfv(GL_LIGHT0, GL_POSITION, light);  // the light mirrored with the scene
    balls(level);
    glFrontFace(GL_CCW);
    glPopMatrix();
    if (stencil) glDisable(GL_STENCIL_TEST);

    // 3. The floor, blended over the mirror images; its edge; 4. the spheres.
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glMaterialfv(GL_FRONT, GL_SPECULAR, none);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);  // the destination alpha stays 1
    floor_tiles(alpha);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_BLEND);
    floor_edge();
    glDisable(GL_COLOR_MATERIAL);
    balls(level);

    glDisable(GL_NORMALIZE);
    glDisable(GL_CULL_FACE);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
}

// ------------------------------------------------------------------ the demo
class FogDemo : public Demo {
public:
    const char* program() const override { return "glshim-fog"; }
    const char* summary() const override {
        return "fog, blending and the stencil buffer: the house in fog with translucent windows, "
               "a stencilled reflection of lit spheres";
    }
    std::vector<std::string> modes() const override { return {"house", "fog-modes", "reflection"}; }
    void default_size(int& w, int& h) const override {
        w = mode == 1 ? 1200 : 800;
        h = mode == 1 ? 420 : 600;
    }
    int stencil_bits() const override { return 8; }
    std::string options_help() const override {
        return "  --fog linear|exp|exp2   the fog of the house mode (default linear)\n"
               "  --density D      GL_FOG_DENSITY of exp and exp2 (default 0.06 and 0.045)\n"
               "  --alpha A        the floor's opacity in the reflection, 0..1 (default 0.55)\n"
               "  --stencil on|off the reflection through the stencil buffer (default on)\n";
    }
    std::string keys_help() const override {
        return "  F next fog mode, +/- the density (exp, exp2) or the floor's opacity, S stencil on/off\n";
    }
    bool option(const std::string& name, const std::string& value, std::string& error) override {
        if (name == "fog") {
            if (value == "linear") fog_ = 0;
            else if (value == "exp") fog_ = 1;
            else if (value == "exp2") fog_ = 2;
            else {
                error = "the fog is linear, exp or exp2";
                return false;
            }
            return true;
        }
        if (name == "density" || name == "alpha") {
            char* end = nullptr;
            const float v = std::strtof(value.c_str(), &end);
            if (!end || *end || !(v >= 0) || (name == "alpha" && v > 1) || v > 10) {
                error = name == "alpha" ? "the opacity is 0 to 1" : "the density is 0 to 10";
                return false;
            }
            (name == "alpha" ? alpha_ : density_) = v;
            return true;
        }
        if (name == "stencil") {
            if (value != "on" && value != "off") {
                error = "on or off";
                return false;
            }
            stencil_ = value == "on";
            return true;
        }
        return Demo::option(name, value, error);
    }
    bool key(int k) override {
        if (k == 'F') fog_ = (fog_ + 1) % 3;
        else if (k == 'S') stencil_ = !stencil_;
        else if (k == '+' || k == '-') {
            const float f = k == '+' ? 1.25f : 0.8f;
            if (mode == 2) alpha_ = std::clamp(alpha_ + (k == '+' ? 0.1f : -0.1f), 0.0f, 1.0f);
            else density_ = std::clamp((density_ > 0 ? density_ : setting(fog_).density) * f, 0.001f, 1.0f);
        } else return false;
        return true;
    }
    std::string status() const override {
        if (mode == 2) {
            char buf[64];
            std::snprintf(buf, sizeof buf, "floor alpha %.2f, stencil %s", alpha_, stencil_ ? "on" : "off");
            return buf;
        }
        return fog_label(setting(mode == 0 ? fog_ : 0));
    }

    void draw(const View& view) override {
        glViewport(0, 0, view.width, view.height);
        glClearColor(0.1f, 0.11f, 0.14f, 1);
        glClearStencil(0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        const Rect all{0, 0, view.width, view.height};
        if (mode == 0) {
            begin_panel(all, kFogColor);
            const FogSetting f = setting(fog_);
            street(all, view, f);
            begin_overlay(view.width, view.height);
            panel_title(all, "house in fog: " + fog_label(f));
            panel_caption(all, "windows blended (SRC_ALPHA, 1 - SRC_ALPHA) last, depth mask off");
            end_overlay();
        } else if (mode == 1) {
            const auto cells = grid(all, 3, 1, 4);
            for (int i = 0; i < 3; ++i) {
                begin_panel(cells[size_t(i)], kFogColor);
                street(cells[size_t(i)], view, setting(i));
            }
            begin_overlay(view.width, view.height);
            const char* const formula[3] = {"f = (end - z) / (end - start)", "f = exp(-density z)",
                                            "f = exp(-(density z)^2)"};
            for (int i = 0; i < 3; ++i) {
                panel_title(cells[size_t(i)], fog_label(setting(i)));
                panel_caption(cells[size_t(i)], formula[i]);
            }
            end_overlay();
        } else {
            begin_panel(all, Rgb{0.1f, 0.11f, 0.14f});
            mirror(all, view, stencil_, alpha_, 4);
            begin_overlay(view.width, view.height);
            char title[96];
            std::snprintf(title, sizeof title, "reflection: %s, floor blended at alpha %.2f",
                          stencil_ ? "through the stencil buffer" : "no stencil test", alpha_);
            panel_title(all, title);
            panel_caption(all,
                          stencil_ ? "floor -> stencil 1; mirrored spheres where stencil == 1; floor blended over"
                                   : "without the stencil test the mirror images spill past the floor");
            end_overlay();
        }
    }

private:
    FogSetting setting(int which) const {
        FogSetting f{GL_LINEAR, 0, 4.0f, 46.0f};
        if (which == 1) f = FogSetting{GL_EXP, density_ > 0 && mode == 0 ? density_ : 0.06f, 0, 1};
        if (which == 2) f = FogSetting{GL_EXP2, density_ > 0 && mode == 0 ? density_ : 0.045f, 0, 1};
        return f;
    }

    int fog_ = 0;         // the house mode's fog: 0 linear, 1 exp, 2 exp2
    float density_ = 0;   // 0: the mode's default
    float alpha_ = 0.55f;  // the floor's opacity in the reflection
    bool stencil_ = true;
};

}  // namespace

int main(int argc, char** argv) {
    FogDemo demo;
    return run_demo(demo, argc, argv);
}
