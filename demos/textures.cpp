// glshim-textures: texture mapping (GL 1.5 section 3.8, the Red Book's
// chapter 9) on the models of the other demos, every image generated in code
// (common/procedural.cpp, common/environment.cpp; no image files):
//
//   house         the house of glshim-views in brick, slate, wooden planks and
//                 glazed windows on grass with a cobbled path: lit (a
//                 directional sun, a white material), GL_MODULATE, every texture
//                 mipmapped by gluBuild2DMipmaps, GL_LINEAR_MIPMAP_LINEAR
//   temple        the Greek temple in marble (tinted by each face's colour:
//                 the texture modulates the lit colour) under terracotta tiles
//   checker       a checkerboard plane receding to the horizon, three ways side
//                 by side: GL_NEAREST and GL_LINEAR without mipmaps (aliasing,
//                 moire near the horizon) and GL_LINEAR_MIPMAP_LINEAR
//   plane         the same plane full size with the filter of --filter (F
//                 cycles); --levels on colours each mipmap level (glTexImage2D
//                 per level) to show which level every pixel uses
//   spheremap     a mirror sphere with GL_SPHERE_MAP texture coordinate
//                 generation (2.11.4) of a sphere map of the surroundings, and
//                 a gold sphere (GL_MODULATE of the lit colour, separate
//                 specular colour), in front of a skybox of the same surroundings
//   cubemap       the same spheres with GL_REFLECTION_MAP and a six-face cube
//                 map (3.8.6); the texture matrix turns the reflection vector
//                 back into the world, so the reflection stays right as the
//                 view turns (a sphere map's cannot)
//   multitexture  a room lit by light maps: unit 0 the base textures, unit 1 a
//                 light map per surface (computed from three lamps), side by
//                 side: the base alone, the light map alone, and both
//                 (GL_REPLACE on unit 0, GL_MODULATE on unit 1)
//   combine       DOT3 bump mapping (GL_COMBINE, 3.8.13): a brick wall's normal
//                 map on unit 0, the vector to a moving point light in the
//                 vertex colour, GL_DOT3_RGB of the two; unit 1 adds an
//                 ambient constant (GL_ADD), unit 2 multiplies by the bricks
//
// Options: --mipmap on|off (house, temple, multitexture, combine), --filter NAME and
// --levels on|off (plane).  Keys: M mipmaps on/off, F next filter (plane),
// L coloured levels (plane).
//
// For the call-stream trace against OSMesa: the lighting is directional and
// every face flat, texture coordinates are affine in the position, so no
// implementation's choice of how to split a polygon shows in the image.
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glu.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/demo_app.h"
#include "common/environment.h"
#include "common/geometry.h"
#include "common/models.h"
#include "common/overlay.h"
#include "common/procedural.h"

namespace {

using namespace glshim_demo;

constexpr float kPi = 3.14159265358979f;

enum Mode { kHouse, kTemple, kChecker, kPlane, kSphereMap, kCubeMap, kMultitexture, kCombine };

struct Filter {
    GLenum min;
    const char* option;
    const char* name;
};
const Filter kFilters[] = {
    {GL_NEAREST, "nearest", "GL_NEAREST"},
    {GL_LINEAR, "linear", "GL_LINEAR"},
    {GL_NEAREST_MIPMAP_NEAREST, "nearest-mipmap-nearest", "GL_NEAREST_MIPMAP_NEAREST"},
    {GL_LINEAR_MIPMAP_NEAREST, "linear-mipmap-nearest", "GL_LINEAR_MIPMAP_NEAREST"},
    {GL_NEAREST_MIPMAP_LINEAR, "nearest-mipmap-linear", "GL_NEAREST_MIPMAP_LINEAR"},
    {GL_LINEAR_MIPMAP_LINEAR, "linear-mipmap-linear", "GL_LINEAR_MIPMAP_LINEAR"},
};
constexpr int kNumFilters = int(sizeof kFilters / sizeof kFilters[0]);
bool is_mipmap(GLenum f) { return f != GL_NEAREST && f != GL_LINEAR; }

// ------------------------------------------------------------------ textures
// A 2D texture of `im`: all levels by gluBuild2DMipmaps, or level 0 only.
GLuint texture_2d(const Image& im, bool mipmaps, GLenum wrap) {
    GLuint id = 0;
    glGenTextures(1, &id);
    glBindTexture(GL_TEXTURE_2D, id);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);  // RGBA8 rows are always 4-aligned
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GLint(wrap));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GLint(wrap));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    if (mipmaps) {
        gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, im.w, im.h, GL_RGBA, GL_UNSIGNED_BYTE, im.rgba.data());
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    } else {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, im.w, im.h, 0, GL_RGBA, GL_UNSIGNED_BYTE, im.rgba.data());
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    }
    return id;
}

void min_filter(GLuint id, GLenum f) {
    glBindTexture(GL_TEXTURE_2D, id);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(f));
}

// Every unit the demo uses off, with an identity texture matrix (before the
// labels: begin_overlay does not touch texturing).
void texturing_off() {
    for (int u = 1; u >= 0; --u) {
        glActiveTexture(GLenum(GL_TEXTURE0 + u));
        glDisable(GL_TEXTURE_2D);
        glDisable(GL_TEXTURE_CUBE_MAP);
        glDisable(GL_TEXTURE_GEN_S);
        glDisable(GL_TEXTURE_GEN_T);
        glDisable(GL_TEXTURE_GEN_R);
        glMatrixMode(GL_TEXTURE);
        glLoadIdentity();
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    }
    glMatrixMode(GL_MODELVIEW);
}

// A vertical gradient over the current viewport (unlit, no depth): two
// triangles whose colour is affine in y.
void backdrop(Rgb top, Rgb bottom) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_LIGHTING);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(bottom.r, bottom.g, bottom.b);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glColor3f(top.r, top.g, top.b);
    glVertex2f(1, 1);
    glColor3f(bottom.r, bottom.g, bottom.b);
    glVertex2f(-1, -1);
    glColor3f(top.r, top.g, top.b);
    glVertex2f(1, 1);
    glVertex2f(-1, 1);
    glEnd();
}

// An opaque dark strip along the bottom (or the top) of panel `r`, under its
// caption (or title): text over a busy texture is hard to read. Call between
// begin_overlay and end_overlay (pixel coordinates, shifted by half a pixel:
// the strip's edges fall on pixel boundaries).
void label_bar(const Rect& r, bool top) {
    const float h = std::round(label_size(r) * (top ? 2.2f : 2.0f));
    const float x0 = float(r.x) - 0.5f, x1 = float(r.x + r.w) - 0.5f;
    const float y0 = (top ? float(r.y + r.h) - h : float(r.y)) - 0.5f, y1 = y0 + h;
    glColor3f(0.05f, 0.055f, 0.07f);
    glBegin(GL_TRIANGLES);
    glVertex2f(x0, y0);
    glVertex2f(x1, y0);
    glVertex2f(x1, y1);
    glVertex2f(x0, y0);
    glVertex2f(x1, y1);
    glVertex2f(x0, y1);
    glEnd();
}

// ------------------------------------------------------------------ the house and the temple
enum Material { kBrick, kSlate, kWood, kWindow, kGrass, kCobbles, kMarble, kTerracotta, kNumMaterials };

// Texture coordinates of a face: s along the face's horizontal direction, t
// up it (up the slope on a roof), in world units times `scale`; or, `fit`,
// the face's extent mapped onto [0, 1] (a door, a window).
void textured_face(const Face& f, float scale, bool fit) {
    const glm::vec3 n = f.normal;
    const glm::vec3 u = std::fabs(n.y) > 0.99f ? glm::vec3(1, 0, 0) : glm::normalize(glm::cross(glm::vec3(0, 1, 0), n));
    const glm::vec3 v = glm::cross(n, u);
    float s0 = 0, s1 = 1, t0 = 0, t1 = 1;
    if (fit) {
        s0 = t0 = 1e9f;
        s1 = t1 = -1e9f;
        for (const auto& p : f.v) {
            s0 = std::min(s0, glm::dot(p, u));
            s1 = std::max(s1, glm::dot(p, u));
            t0 = std::min(t0, glm::dot(p, v));
            t1 = std::max(t1, glm::dot(p, v));
        }
    }
    glNormal3f(n.x, n.y, n.z);
    glBegin(GL_POLYGON);
    for (const auto& p : f.v) {
        if (fit) glTexCoord2f((glm::dot(p, u) - s0) / (s1 - s0), (glm::dot(p, v) - t0) / (t1 - t0));
        else glTexCoord2f(glm::dot(p, u) * scale, glm::dot(p, v) * scale);
        glVertex3f(p.x, p.y, p.z);
    }
    glEnd();
}

Material house_material(const Face& f) {
    if (f.part == kPartDoor) return kWood;
    if (f.part == kPartGlass) return kWindow;
    if (f.part == kPartChimney) return kBrick;
    if (f.normal.y > 0.2f && f.normal.y < 0.99f) return kSlate;
    return kBrick;
}

Material temple_material(const Face& f) {
    return f.color.r > 0.7f && f.color.g < 0.5f ? kTerracotta : kMarble;  // the roof's colour
}

// The ground in y = 0 as a rectangle of triangles with texture coordinates
// x * scale, -z * scale.
void ground_rect(float x0, float x1, float z0, float z1, float scale) {
    auto v = [&](float x, float z) {
        glTexCoord2f(x * scale, -z * scale);
        glVertex3f(x, 0, z);
    };
    glNormal3f(0, 1, 0);
    glBegin(GL_TRIANGLES);
    v(x0, z1);
    v(x1, z1);
    v(x1, z0);
    v(x0, z1);
    v(x1, z0);
    v(x0, z0);
    glEnd();
}

void sun_light(const GLfloat dir[4], float diffuse, float ambient) {
    const GLfloat d[4] = {diffuse, diffuse * 0.97f, diffuse * 0.9f, 1}, a[4] = {ambient, ambient, ambient * 1.08f, 1},
                  none[4] = {0, 0, 0, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, d);
    glLightfv(GL_LIGHT0, GL_SPECULAR, none);
    glLightfv(GL_LIGHT0, GL_AMBIENT, none);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, a);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glMaterialfv(GL_FRONT, GL_SPECULAR, none);
}

// ------------------------------------------------------------------ the reflective spheres
// A cube of half-size 1 around the eye with the cube map on it, its texture
// coordinates its positions (the direction each point is seen in), drawn
// first without depth: the surroundings at infinity.
void skybox(GLuint cube) {
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_LIGHTING);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    static const int faces[6][4] = {{1, 3, 7, 5}, {0, 4, 6, 2}, {2, 6, 7, 3}, {0, 1, 5, 4}, {4, 5, 7, 6}, {0, 2, 3, 1}};
    glBegin(GL_TRIANGLES);
    for (const auto& f : faces) {
        for (int k : {0, 1, 2, 0, 2, 3}) {
            const int i = f[k];
            const float x = i & 1 ? 1.0f : -1.0f, y = i & 2 ? 1.0f : -1.0f, z = i & 4 ? 1.0f : -1.0f;
            glTexCoord3f(x, y, z);
            glVertex3f(x, y, z);
        }
    }
    glEnd();
    glDisable(GL_TEXTURE_CUBE_MAP);
}

// ------------------------------------------------------------------ the room of light maps
struct Lamp {
    glm::vec3 pos;
    glm::vec3 color;
};
const Lamp kLamps[] = {
    {{-2.75f, 1.9f, -4.4f}, {1.0f, 0.6f, 0.22f}},
    {{2.75f, 1.9f, -3.2f}, {1.0f, 0.72f, 0.36f}},
    {{0.0f, 2.5f, -5.75f}, {0.45f, 0.62f, 1.0f}},
};

// A surface of the room: origin, the edges along s and t, its normal (into
// the room), the base material and how many repeats of it.
struct Wall {
    glm::vec3 o, a, b, n;
    Material base;
    float rs, rt;
};
const Wall kRoom[] = {
    {{-3, 0, 0}, {6, 0, 0}, {0, 0, -6}, {0, 1, 0}, kCobbles, 3, 3},   // floor
    {{-3, 0, -6}, {6, 0, 0}, {0, 3, 0}, {0, 0, 1}, kBrick, 4, 2},     // back wall
    {{-3, 0, 0}, {0, 0, -6}, {0, 3, 0}, {1, 0, 0}, kBrick, 4, 2},     // left wall
    {{3, 0, -6}, {0, 0, 6}, {0, 3, 0}, {-1, 0, 0}, kBrick, 4, 2},     // right wall
    {{-3, 3, -6}, {6, 0, 0}, {0, 0, 6}, {0, -1, 0}, kWood, 3, 3},     // ceiling
};
constexpr int kLightMapSize = 64;

// The light a point receives from the lamps (diffuse, inverse-square with a
// constant term, plus a little ambient), clamped to 1.
Image light_map(const Wall& w) {
    Image im(kLightMapSize, kLightMapSize);
    for (int j = 0; j < kLightMapSize; ++j)
        for (int i = 0; i < kLightMapSize; ++i) {
            const glm::vec3 p =
                w.o + w.a * ((float(i) + 0.5f) / kLightMapSize) + w.b * ((float(j) + 0.5f) / kLightMapSize);
            glm::vec3 c(0.11f, 0.11f, 0.13f);
            for (const Lamp& l : kLamps) {
                const glm::vec3 d = l.pos - p;
                const float dist2 = glm::dot(d, d);
                const float ndl = std::max(0.0f, glm::dot(w.n, d) / std::sqrt(dist2));
                c += l.color * (ndl * 3.2f / (0.5f + dist2));
            }
            im.set(i, j, c.r, c.g, c.b);
        }
    return im;
}

// ------------------------------------------------------------------ the demo
class TexturesDemo : public Demo {
public:
    TexturesDemo() : house_(make_house()), temple_(make_temple()) {}
    const char* program() const override { return "glshim-textures"; }
    const char* summary() const override {
        return "texture mapping: a textured house and temple, mipmaps on a receding checkerboard, sphere and "
               "cube environment maps, light maps by multitexture, DOT3 bump mapping (every image generated in code)";
    }
    std::vector<std::string> modes() const override {
        return {"house", "temple", "checker", "plane", "spheremap", "cubemap", "multitexture", "combine"};
    }
    void default_size(int& w, int& h) const override {
        const bool wide = mode == kChecker || mode == kMultitexture || mode == kCombine;
        w = wide ? 1200 : 800;
        h = wide ? 420 : 600;
    }
    std::string options_help() const override {
        return "  --mipmap on|off  house, temple, multitexture, combine: GL_LINEAR_MIPMAP_LINEAR or GL_LINEAR\n"
               "                   (default on)\n"
               "  --filter NAME    plane: the minification filter, nearest, linear, nearest-mipmap-nearest,\n"
               "                   linear-mipmap-nearest, nearest-mipmap-linear, linear-mipmap-linear (default)\n"
               "  --levels on|off  plane: each mipmap level in its own colour (default off)\n";
    }
    std::string keys_help() const override {
        return "  M mipmaps on/off, F next minification filter (plane), L coloured mipmap levels (plane)\n";
    }
    bool option(const std::string& name, const std::string& value, std::string& error) override {
        if (name == "mipmap" || name == "levels") {
            if (value != "on" && value != "off") {
                error = "on or off";
                return false;
            }
            (name == "mipmap" ? mipmap_ : levels_) = value == "on";
            return true;
        }
        if (name == "filter") {
            for (int i = 0; i < kNumFilters; ++i)
                if (value == kFilters[i].option) {
                    filter_ = i;
                    return true;
                }
            error = "nearest, linear, nearest-mipmap-nearest, linear-mipmap-nearest, nearest-mipmap-linear or "
                    "linear-mipmap-linear";
            return false;
        }
        return Demo::option(name, value, error);
    }
    bool key(int k) override {
        if (k == 'M') {
            if (mode == kPlane) {  // the filter's counterpart with / without mipmaps
                static const int other[kNumFilters] = {2, 5, 0, 1, 0, 1};
                filter_ = other[filter_];
            } else mipmap_ = !mipmap_;
        } else if (k == 'F') filter_ = (filter_ + 1) % kNumFilters;
        else if (k == 'L') levels_ = !levels_;
        else return false;
        return true;
    }
    bool animated() const override { return mode == kCombine; }  // the moving light
    std::string status() const override {
        if (mode == kPlane) return std::string(kFilters[filter_].name) + (levels_ ? ", coloured levels" : "");
        if (mode == kHouse || mode == kTemple || mode == kMultitexture || mode == kCombine)
            return mipmap_ ? "mipmaps" : "no mipmaps";
        return "";
    }

    void init() override { make_textures(); }

    void draw(const View& view) override {
        make_textures();  // a window may have switched to a mode whose textures are not made yet
        glViewport(0, 0, view.width, view.height);
        glClearColor(0.1f, 0.11f, 0.14f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        const Rect all{0, 0, view.width, view.height};
        switch (Mode(mode)) {
            case kHouse:
            case kTemple: draw_building(all, view); break;
            case kChecker: draw_checker(all, view); break;
            case kPlane: draw_plane(all, view); break;
            case kSphereMap:
            case kCubeMap: draw_spheres(all, view); break;
            case kMultitexture: draw_room(all, view); break;
            case kCombine: draw_bump(all, view); break;
        }
    }

private:
    // The textures of the current mode, made the first time it is drawn
    // (a trace of one mode then carries only its own images).
    void make_textures() {
        const bool building = mode == kHouse || mode == kTemple || mode == kMultitexture || mode == kCombine;
        if (building && !tex_[kBrick]) {
            tex_[kBrick] = texture_2d(bricks_image(128, 8, 4), true, GL_REPEAT);
            tex_[kWood] = texture_2d(planks_image(64, 128, 5), true, GL_REPEAT);
            tex_[kCobbles] = texture_2d(cobbles_image(128, 5), true, GL_REPEAT);
        }
        if ((mode == kHouse || mode == kTemple) && !tex_[kSlate]) {
            tex_[kSlate] = texture_2d(roof_tiles_image(128, 5, 4, 0.42f, 0.46f, 0.55f), true, GL_REPEAT);
            tex_[kWindow] = texture_2d(window_image(64), true, GL_CLAMP_TO_EDGE);
            tex_[kGrass] = texture_2d(grass_image(128), true, GL_REPEAT);
            tex_[kMarble] = texture_2d(marble_image(128), true, GL_REPEAT);
            tex_[kTerracotta] = texture_2d(roof_tiles_image(128, 6, 5, 0.78f, 0.4f, 0.26f), true, GL_REPEAT);
        }
        if ((mode == kChecker || mode == kPlane) && !checker_plain_) {
            const float light[3] = {0.94f, 0.93f, 0.88f}, dark[3] = {0.14f, 0.16f, 0.24f};
            const Image ch = checker_image(256, 8, light, dark);
            checker_plain_ = texture_2d(ch, false, GL_REPEAT);
            checker_mip_ = texture_2d(ch, true, GL_REPEAT);
            checker_levels_ = coloured_levels(light, dark);
        }
        if ((mode == kSphereMap || mode == kCubeMap) && !cube_) {
            glGenTextures(1, &cube_);
            glBindTexture(GL_TEXTURE_CUBE_MAP, cube_);
            for (int f = 0; f < 6; ++f) {
                const Image im = cube_face_image(f, 256);
                glTexImage2D(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), 0, GL_RGBA, im.w, im.h, 0, GL_RGBA,
                             GL_UNSIGNED_BYTE, im.rgba.data());
            }
            glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
            glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        }
        if (mode == kSphereMap && !sphere_map_)
            sphere_map_ = texture_2d(sphere_map_image(256), false, GL_CLAMP_TO_EDGE);
        if (mode == kCombine && !normal_map_) normal_map_ = texture_2d(bricks_normal_map(128, 8, 4), true, GL_REPEAT);
        if (mode == kMultitexture && !light_maps_[0])
            for (int i = 0; i < int(sizeof kRoom / sizeof kRoom[0]); ++i)
                light_maps_[i] = texture_2d(light_map(kRoom[i]), false, GL_CLAMP_TO_EDGE);
    }

    // ---------------------------------------------------------------- house, temple
    void draw_building(const Rect& r, const View& view) {
        const bool house = mode == kHouse;
        const GLenum minf = mipmap_ ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR;
        for (GLuint id : tex_)
            if (id) min_filter(id, minf);
        begin_panel(r, Rgb{0, 0, 0});
        backdrop(Rgb{0.34f, 0.52f, 0.8f}, Rgb{0.8f, 0.86f, 0.92f});

        const Model& m = house ? house_ : temple_;
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluPerspective(house ? 38.0 : 40.0, r.aspect(), 0.5, 120.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        const glm::vec3 c = house ? glm::vec3(0, 1.7f, 0) : glm::vec3(0, 2.4f, 0);
        const glm::vec3 eye = c + (house ? glm::vec3(5.8f, 1.7f, 8.6f) : glm::vec3(10.5f, 2.6f, 13.5f)) / view.zoom;
        gluLookAt(eye.x, eye.y, eye.z, c.x, c.y, c.z, 0, 1, 0);
        glTranslatef(c.x, c.y, c.z);
        glRotatef(view.pitch, 1, 0, 0);
        glRotatef(view.yaw, 0, 1, 0);
        glTranslatef(-c.x, -c.y, -c.z);

        const GLfloat sun[4] = {-0.45f, 0.75f, 0.62f, 0};
        sun_light(sun, 0.78f, 0.38f);
        glEnable(GL_DEPTH_TEST);
        glEnable(GL_CULL_FACE);
        glEnable(GL_TEXTURE_2D);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

        // The ground: grass, and in front of the house's door a cobbled path
        // (side by side, never on top of each other).
        glColor3f(1, 1, 1);
        const float g = 40.0f;
        glBindTexture(GL_TEXTURE_2D, tex_[kGrass]);
        if (house) {
            const float px = 0.6f, pz = 1.68f;
            ground_rect(-g, g, -g, pz, 0.5f);
            ground_rect(-g, -px, pz, g, 0.5f);
            ground_rect(px, g, pz, g, 0.5f);
            glBindTexture(GL_TEXTURE_2D, tex_[kCobbles]);
            ground_rect(-px, px, pz, g, 0.8f);
        } else {
            ground_rect(-g, g, -g, g, 0.5f);
        }

        for (int mat = 0; mat < kNumMaterials; ++mat) {
            if (!tex_[mat]) continue;
            glBindTexture(GL_TEXTURE_2D, tex_[mat]);
            for (const Face& f : m.faces) {
                if ((house ? house_material(f) : temple_material(f)) != mat) continue;
                if (house) glColor3f(1, 1, 1);
                else glColor3f(std::min(1.0f, f.color.r * 1.08f), std::min(1.0f, f.color.g * 1.08f),
                               std::min(1.0f, f.color.b * 1.08f));
                const bool fit = mat == kWood || mat == kWindow;
                const float scale = mat == kMarble ? 0.35f : mat == kTerracotta ? 0.6f : 1.0f;
                textured_face(f, scale, fit);
            }
        }
        glDisable(GL_TEXTURE_2D);
        glDisable(GL_COLOR_MATERIAL);
        glDisable(GL_CULL_FACE);
        glDisable(GL_LIGHTING);
        glDisable(GL_DEPTH_TEST);
        texturing_off();

        begin_overlay(r.w, r.h);
        panel_title(r, house ? "textured house: brick, slate, planks, glass, cobbles, grass"
                             : "textured temple: marble tinted by each face's colour, terracotta tiles");
        label_bar(r, false);
        panel_caption(r, std::string("every texture generated in code; lit, GL_MODULATE, ") +
                             (mipmap_ ? "gluBuild2DMipmaps, GL_LINEAR_MIPMAP_LINEAR" : "GL_LINEAR (no mipmaps)"));
        end_overlay();
    }

    // ---------------------------------------------------------------- the checkerboard
    // Mipmap levels 0..8 of the 256x256 checkerboard, each level tinted its
    // own colour (red, orange, yellow, green, cyan, blue, violet, magenta,
    // grey), given one by one with glTexImage2D; levels where a square is
    // smaller than a texel are the average.
    GLuint coloured_levels(const float light[3], const float dark[3]) {
        static const float tint[9][3] = {{1, 0.25f, 0.2f},   {1, 0.62f, 0.15f}, {1, 0.95f, 0.2f},
                                         {0.3f, 0.9f, 0.3f}, {0.2f, 0.85f, 0.95f}, {0.3f, 0.45f, 1},
                                         {0.7f, 0.4f, 1},    {1, 0.4f, 0.85f},  {0.7f, 0.7f, 0.7f}};
        GLuint id = 0;
        glGenTextures(1, &id);
        glBindTexture(GL_TEXTURE_2D, id);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        for (int level = 0, size = 256; size >= 1; ++level, size /= 2) {
            float a[3], b[3];
            for (int i = 0; i < 3; ++i) {
                a[i] = light[i] * tint[level][i];
                b[i] = dark[i] * tint[level][i] + 0.08f * tint[level][i];
                if (size < 8) a[i] = b[i] = (a[i] + b[i]) / 2;
            }
            const Image im = checker_image(size, std::min(size, 8), a, b);
            glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, im.rgba.data());
        }
        return id;
    }

    // The plane y = 0 seen from 1.2 above it, looking a little down, out
    // to z = -400 (100 repeats of the 256x256 checkerboard of 8 x 8 squares).
    void checker_plane(const Rect& r, const View& view, GLuint tex, GLenum minf) {
        begin_panel(r, Rgb{0, 0, 0});
        backdrop(Rgb{0.2f, 0.36f, 0.66f}, Rgb{0.75f, 0.82f, 0.9f});
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluPerspective(50.0, r.aspect(), 0.1, 600.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glRotatef(10.0f + view.pitch, 1, 0, 0);
        glRotatef(view.yaw + 8.0f, 0, 1, 0);
        glTranslatef(0, -1.2f / view.zoom, 0);
        glEnable(GL_TEXTURE_2D);
        glBindTexture(GL_TEXTURE_2D, tex);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(minf));
        // Magnified: GL_NEAREST with the min filters that take the nearest texel of a level.
        const bool nearest =
            minf == GL_NEAREST || minf == GL_NEAREST_MIPMAP_NEAREST || minf == GL_NEAREST_MIPMAP_LINEAR;
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, nearest ? GL_NEAREST : GL_LINEAR);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        glEnable(GL_DEPTH_TEST);
        glColor3f(1, 1, 1);
        const float e = 400.0f;
        glBegin(GL_TRIANGLES);
        auto v = [](float x, float z) {
            glTexCoord2f(x / 4, -z / 4);
            glVertex3f(x, 0, z);
        };
        v(-e, 4);
        v(e, 4);
        v(e, -e);
        v(-e, 4);
        v(e, -e);
        v(-e, -e);
        glEnd();
        glDisable(GL_DEPTH_TEST);
        texturing_off();
    }

    void draw_checker(const Rect& all, const View& view) {
        const auto cells = grid(all, 3, 1, 4);
        const GLenum f[3] = {GL_NEAREST, GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR};
        for (int i = 0; i < 3; ++i)
            checker_plane(cells[size_t(i)], view, i == 2 ? checker_mip_ : checker_plain_, f[i]);
        begin_overlay(all.w, all.h);
        const char* title[3] = {"GL_NEAREST", "GL_LINEAR", "GL_LINEAR_MIPMAP_LINEAR"};
        const char* caption[3] = {"one texel per pixel: moire at the horizon", "four texels: still aliased far away",
                                  "gluBuild2DMipmaps: grey at the horizon"};
        for (int i = 0; i < 3; ++i) {
            panel_title(cells[size_t(i)], title[i]);
            label_bar(cells[size_t(i)], false);
            panel_caption(cells[size_t(i)], caption[i]);
        }
        end_overlay();
    }

    void draw_plane(const Rect& all, const View& view) {
        const Filter& f = kFilters[filter_];
        const GLuint tex = levels_ ? checker_levels_ : is_mipmap(f.min) ? checker_mip_ : checker_plain_;
        checker_plane(all, view, tex, f.min);
        begin_overlay(all.w, all.h);
        panel_title(all, std::string("receding checkerboard: ") + f.name);
        label_bar(all, false);
        panel_caption(all, levels_            ? "levels in colour: red 0, orange 1, yellow 2, green 3, cyan 4, blue 5"
                           : is_mipmap(f.min) ? "mipmaps by gluBuild2DMipmaps (256x256 .. 1x1)"
                                              : "no mipmaps: 256x256, level 0 only");
        end_overlay();
    }

    // ---------------------------------------------------------------- the reflective spheres
    void draw_spheres(const Rect& r, const View& view) {
        const bool cube = mode == kCubeMap;
        begin_panel(r, Rgb{0, 0, 0});
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluPerspective(45.0, r.aspect(), 0.1, 50.0);
        glMatrixMode(GL_MODELVIEW);
        // The view turns about the spheres: the rotation part alone for the skybox.
        glLoadIdentity();
        glRotatef(view.pitch, 1, 0, 0);
        glRotatef(view.yaw, 0, 1, 0);
        skybox(cube_);
        glLoadIdentity();
        glTranslatef(0, 0, -4.2f / view.zoom);
        glRotatef(view.pitch, 1, 0, 0);
        glRotatef(view.yaw, 0, 1, 0);

        const GLfloat light[4] = {-0.45f, 0.55f, 0.7f, 0}, white[4] = {1, 1, 1, 1}, none[4] = {0, 0, 0, 1},
                      amb[4] = {0.3f, 0.3f, 0.3f, 1};
        glLightfv(GL_LIGHT0, GL_POSITION, light);
        glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
        glLightfv(GL_LIGHT0, GL_SPECULAR, white);
        glLightfv(GL_LIGHT0, GL_AMBIENT, none);
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
        glEnable(GL_LIGHT0);
        glEnable(GL_DEPTH_TEST);
        glEnable(GL_CULL_FACE);
        glEnable(GL_NORMALIZE);
        glShadeModel(GL_SMOOTH);

        if (cube) {
            glEnable(GL_TEXTURE_CUBE_MAP);
            glBindTexture(GL_TEXTURE_CUBE_MAP, cube_);
            for (GLenum c : {GL_S, GL_T, GL_R}) glTexGeni(c, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
            glEnable(GL_TEXTURE_GEN_R);
            // The reflection vector is in eye space; the inverse of the view's
            // rotation takes it back to the cube map's (world) axes.
            glMatrixMode(GL_TEXTURE);
            glLoadIdentity();
            glRotatef(-view.yaw, 0, 1, 0);
            glRotatef(-view.pitch, 1, 0, 0);
            glMatrixMode(GL_MODELVIEW);
        } else {
            glEnable(GL_TEXTURE_2D);
            glBindTexture(GL_TEXTURE_2D, sphere_map_);
            for (GLenum c : {GL_S, GL_T}) glTexGeni(c, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
        }
        glEnable(GL_TEXTURE_GEN_S);
        glEnable(GL_TEXTURE_GEN_T);

        // The mirror: the reflection alone.
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        glDisable(GL_LIGHTING);
        glPushMatrix();
        glTranslatef(-0.45f, 0.05f, 0);
        tetra_sphere(5, SphereNormals::Vertex);
        glPopMatrix();
        // Gold: the reflection times the lit colour, the highlight added after
        // texturing (GL_SEPARATE_SPECULAR_COLOR).
        const GLfloat gold_a[4] = {0.55f, 0.42f, 0.16f, 1}, gold_d[4] = {0.9f, 0.7f, 0.28f, 1},
                      gold_s[4] = {0.8f, 0.75f, 0.6f, 1};
        glMaterialfv(GL_FRONT, GL_AMBIENT, gold_a);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, gold_d);
        glMaterialfv(GL_FRONT, GL_SPECULAR, gold_s);
        glMaterialf(GL_FRONT, GL_SHININESS, 50.0f);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        glEnable(GL_LIGHTING);
        glPushMatrix();
        glTranslatef(1.35f, -0.55f, 0.9f);
        glScalef(0.45f, 0.45f, 0.45f);
        tetra_sphere(4, SphereNormals::Vertex);
        glPopMatrix();

        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
        glMaterialfv(GL_FRONT, GL_SPECULAR, none);
        glDisable(GL_LIGHTING);
        glDisable(GL_NORMALIZE);
        glDisable(GL_CULL_FACE);
        glDisable(GL_DEPTH_TEST);
        texturing_off();

        begin_overlay(r.w, r.h);
        if (cube) {
            panel_title(r, "cube map: GL_REFLECTION_MAP texgen, six faces of 256x256");
            label_bar(r, false);
            panel_caption(r, "the texture matrix turns the eye-space reflection back to the world: turn the view");
        } else {
            panel_title(r, "sphere map: GL_SPHERE_MAP texgen of a 256x256 mirrored-ball image");
            label_bar(r, false);
            panel_caption(r, "the reflection is fixed to the eye: turned, it no longer matches the sky");
        }
        end_overlay();
    }

    // ---------------------------------------------------------------- light maps
    void room(int panel) {
        glMatrixMode(GL_MODELVIEW);
        for (int i = 0; i < int(sizeof kRoom / sizeof kRoom[0]); ++i) {
            const Wall& w = kRoom[i];
            if (panel != 1) {
                glActiveTexture(GL_TEXTURE0);
                glEnable(GL_TEXTURE_2D);
                glBindTexture(GL_TEXTURE_2D, tex_[w.base]);
                glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
            }
            if (panel != 0) {
                // Unit 1 (or unit 0 alone): the light map, times what the unit
                // before it made (GL_MODULATE), or alone (GL_REPLACE).
                const GLenum unit = panel == 1 ? GL_TEXTURE0 : GL_TEXTURE1;
                glActiveTexture(unit);
                glEnable(GL_TEXTURE_2D);
                glBindTexture(GL_TEXTURE_2D, light_maps_[i]);
                glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, panel == 1 ? GL_REPLACE : GL_MODULATE);
            }
            const GLenum light_unit = panel == 1 ? GL_TEXTURE0 : GL_TEXTURE1;
            glBegin(GL_TRIANGLES);
            for (int k : {0, 1, 2, 0, 2, 3}) {
                const float s = (k == 1 || k == 2) ? 1.0f : 0.0f, t = k >= 2 ? 1.0f : 0.0f;
                const glm::vec3 p = w.o + w.a * s + w.b * t;
                if (panel != 1) glMultiTexCoord2f(GL_TEXTURE0, s * w.rs, t * w.rt);
                if (panel != 0) glMultiTexCoord2f(light_unit, s, t);
                glVertex3f(p.x, p.y, p.z);
            }
            glEnd();
            texturing_off();
        }
        // The lamps: small glowing squares facing the room.
        glBegin(GL_TRIANGLES);
        for (const Lamp& l : kLamps) {
            glColor3f(std::min(1.0f, l.color.r * 1.2f + 0.2f), std::min(1.0f, l.color.g * 1.2f + 0.2f),
                      std::min(1.0f, l.color.b * 1.2f + 0.2f));
            const bool side = std::fabs(l.pos.x) > 2.5f;
            const glm::vec3 a = side ? glm::vec3(0, 0, 0.14f) : glm::vec3(0.14f, 0, 0), b(0, 0.18f, 0);
            const glm::vec3 p = l.pos + (side ? glm::vec3(l.pos.x > 0 ? -0.2f : 0.2f, 0, 0) : glm::vec3(0, 0, 0.2f));
            for (const glm::vec3& q : {p - a - b, p + a - b, p + a + b, p - a - b, p + a + b, p - a + b})
                glVertex3f(q.x, q.y, q.z);
        }
        glEnd();
        glColor3f(1, 1, 1);
    }

    void draw_room(const Rect& all, const View& view) {
        const GLenum minf = mipmap_ ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR;
        for (Material m : {kBrick, kWood, kCobbles}) min_filter(tex_[m], minf);
        const auto cells = grid(all, 3, 1, 4);
        for (int i = 0; i < 3; ++i) {
            const Rect& r = cells[size_t(i)];
            begin_panel(r, Rgb{0.02f, 0.02f, 0.03f});
            glMatrixMode(GL_PROJECTION);
            glLoadIdentity();
            gluPerspective(56.0, r.aspect(), 0.1, 30.0);
            glMatrixMode(GL_MODELVIEW);
            glLoadIdentity();
            gluLookAt(0, 1.5, 1.6f / view.zoom, 0, 1.3, -4, 0, 1, 0);
            glTranslatef(0, 1.5f, -3);
            glRotatef(view.pitch, 1, 0, 0);
            glRotatef(view.yaw, 0, 1, 0);
            glTranslatef(0, -1.5f, 3);
            glEnable(GL_DEPTH_TEST);
            glDisable(GL_LIGHTING);
            glColor3f(1, 1, 1);
            room(i);
            glDisable(GL_DEPTH_TEST);
        }
        begin_overlay(all.w, all.h);
        const char* title[3] = {"unit 0: base textures", "unit 1: light maps", "unit 0 x unit 1"};
        const char* caption[3] = {"GL_REPLACE", "GL_REPLACE, 64x64 each", "GL_MODULATE on unit 1"};
        for (int i = 0; i < 3; ++i) {
            label_bar(cells[size_t(i)], true);
            panel_title(cells[size_t(i)], title[i]);
            label_bar(cells[size_t(i)], false);
            panel_caption(cells[size_t(i)], caption[i]);
        }
        end_overlay();
    }

    // ---------------------------------------------------------------- DOT3 bump mapping
    // A brick wall in the plane z = 0 (x -2..2, y -1.5..1.5), its tangent
    // frame the world's axes (s along x, t along y, the normal +z), lit by a
    // point light in front of it: each vertex carries the unit vector to the
    // light as its colour ((L + 1) / 2), and GL_DOT3_RGB of that and the
    // normal map's texel is the diffuse term per pixel (GL 1.5 table 3.24).
    //   panel 0: the normal map (GL_REPLACE)
    //   panel 1: unit 0, GL_COMBINE GL_DOT3_RGB (TEXTURE, PRIMARY_COLOR)
    //   panel 2: unit 1 adds an ambient GL_CONSTANT (GL_ADD), unit 2 multiplies
    //            by the bricks (GL_MODULATE)
    void bump_wall(int panel, const glm::vec3& light) {
        glActiveTexture(GL_TEXTURE0);
        glEnable(GL_TEXTURE_2D);
        glBindTexture(GL_TEXTURE_2D, normal_map_);
        if (panel == 0) {
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        } else {
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
            glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGB);
            glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
            glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_SRC_COLOR);
            glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
            glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_SRC_COLOR);
            glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE);
            glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_PRIMARY_COLOR);
            glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_ALPHA);
        }
        if (panel == 2) {
            // A unit only works with a complete texture enabled: unit 1 has
            // the bricks too, though its combiner does not read them.
            const GLfloat ambient[4] = {0.16f, 0.16f, 0.18f, 1};
            glActiveTexture(GL_TEXTURE1);
            glEnable(GL_TEXTURE_2D);
            glBindTexture(GL_TEXTURE_2D, tex_[kBrick]);
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
            glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_ADD);
            glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_PREVIOUS);
            glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_SRC_COLOR);
            glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_CONSTANT);
            glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_SRC_COLOR);
            glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, ambient);
            glActiveTexture(GL_TEXTURE2);
            glEnable(GL_TEXTURE_2D);
            glBindTexture(GL_TEXTURE_2D, tex_[kBrick]);
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
            glActiveTexture(GL_TEXTURE0);
        }
        const int nx = 32, ny = 24;
        auto vertex = [&](int i, int j) {
            const glm::vec3 p(-2.0f + 4.0f * float(i) / nx, -1.5f + 3.0f * float(j) / ny, 0);
            const glm::vec3 l = glm::normalize(light - p);
            glColor3f((l.x + 1) / 2, (l.y + 1) / 2, (l.z + 1) / 2);
            const float s = (p.x + 2) * 0.5f, t = (p.y + 1.5f) * 0.5f;
            glMultiTexCoord2f(GL_TEXTURE0, s, t);
            if (panel == 2) {
                glMultiTexCoord2f(GL_TEXTURE1, s, t);
                glMultiTexCoord2f(GL_TEXTURE2, s, t);
            }
            glVertex3f(p.x, p.y, p.z);
        };
        glBegin(GL_TRIANGLES);
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                vertex(i, j);
                vertex(i + 1, j);
                vertex(i + 1, j + 1);
                vertex(i, j);
                vertex(i + 1, j + 1);
                vertex(i, j + 1);
            }
        glEnd();
        for (int u = 2; u >= 1; --u) {  // texturing_off() sees to units 0 and 1
            glActiveTexture(GLenum(GL_TEXTURE0 + u));
            glDisable(GL_TEXTURE_2D);
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        }
        texturing_off();
        // The light: a small bright square.
        glColor3f(1.0f, 0.95f, 0.6f);
        glBegin(GL_TRIANGLES);
        const float k = 0.06f;
        for (const glm::vec2& q : {glm::vec2(-k, -k), glm::vec2(k, -k), glm::vec2(k, k), glm::vec2(-k, -k),
                                   glm::vec2(k, k), glm::vec2(-k, k)})
            glVertex3f(light.x + q.x, light.y + q.y, light.z);
        glEnd();
    }

    void draw_bump(const Rect& all, const View& view) {
        const GLenum minf = mipmap_ ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR;
        min_filter(tex_[kBrick], minf);
        min_filter(normal_map_, minf);
        const float t = float(view.time);
        const glm::vec3 light(-0.9f + 1.1f * std::cos(t * 0.8f), 0.5f + 0.6f * std::sin(t * 1.1f), 0.7f);
        const auto cells = grid(all, 3, 1, 4);
        for (int i = 0; i < 3; ++i) {
            const Rect& r = cells[size_t(i)];
            begin_panel(r, Rgb{0.03f, 0.03f, 0.04f});
            glMatrixMode(GL_PROJECTION);
            glLoadIdentity();
            gluPerspective(40.0, r.aspect(), 0.5, 30.0);
            glMatrixMode(GL_MODELVIEW);
            glLoadIdentity();
            gluLookAt(0.9, 0.35, 5.8 / view.zoom, 0, 0, 0, 0, 1, 0);
            glRotatef(view.pitch, 1, 0, 0);
            glRotatef(view.yaw, 0, 1, 0);
            glDisable(GL_LIGHTING);
            glEnable(GL_DEPTH_TEST);
            glShadeModel(GL_SMOOTH);
            bump_wall(i, light);
            glDisable(GL_DEPTH_TEST);
        }
        begin_overlay(all.w, all.h);
        const char* title[3] = {"unit 0: a normal map", "GL_DOT3_RGB: N . L per pixel", "+ ambient, x bricks"};
        const char* caption[3] = {"the bricks' height field as (N + 1) / 2", "L to the light in the vertex colour",
                                  "unit 1 GL_ADD GL_CONSTANT, unit 2 GL_MODULATE"};
        for (int i = 0; i < 3; ++i) {
            label_bar(cells[size_t(i)], true);
            panel_title(cells[size_t(i)], title[i]);
            label_bar(cells[size_t(i)], false);
            panel_caption(cells[size_t(i)], caption[i]);
        }
        end_overlay();
    }

    Model house_, temple_;
    GLuint tex_[kNumMaterials] = {};
    GLuint checker_plain_ = 0, checker_mip_ = 0, checker_levels_ = 0, cube_ = 0, sphere_map_ = 0, normal_map_ = 0;
    GLuint light_maps_[5] = {};
    bool mipmap_ = true, levels_ = false;
    int filter_ = 5;  // linear-mipmap-linear
};

}  // namespace

int main(int argc, char** argv) {
    TexturesDemo demo;
    return run_demo(demo, argc, argv);
}
