// glshim-views: the classical views of chapter 5 (Angel, "Viewing") of a house
// and of a Greek temple. Every view is built only from glOrtho, glFrustum,
// gluLookAt and glMultMatrix (the oblique shear, and the mouse's turn):
//
//   front / top / side   multiview orthographic: glOrtho, gluLookAt along an axis
//   isometric            glOrtho, gluLookAt from (1,1,1): the three axes equally foreshortened
//   dimetric             from (1,0.55,1): two axes equally foreshortened
//   trimetric            from (0.5,0.75,1): all three different
//   cavalier / cabinet   glOrtho * H, the shear H(alpha, L) of the front view:
//                        receding lines at 45 degrees, full (L = 1) or half (L = 1/2) length
//   one-point            glFrustum, the view direction along -z (front face parallel
//                        to the picture plane); off-axis window to frame the object
//   two-point            glFrustum, a horizontal view direction at 40 degrees (verticals stay vertical)
//   three-point          glFrustum, looking down at a corner (verticals converge too)
//
// The CPU only works out numbers to pass to these calls (the frame that fits
// the object), from the same math as the GL's.
//
// Modes: all (the eleven views in a grid) and each view by name.
// Options: --object house|temple.  Keys: H house, T temple, O toggles.
#include <GL/gl.h>
#include <GL/glu.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "common/demo_app.h"
#include "common/models.h"
#include "common/overlay.h"

namespace {

using namespace glshim_demo;

// ------------------------------------------------------------------ the models
// (common/models.h: the house and the temple)

// The model in immediate mode: faces shaded by a fixed direction in object
// space (so a face keeps its tone in every view), then the edges in dark lines.
void draw_model(const Model& m) {
    const glm::vec3 sun = glm::normalize(glm::vec3(0.35f, 0.8f, 0.5f));
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    for (const Face& f : m.faces) {
        const float k = 0.5f + 0.5f * std::max(0.0f, glm::dot(f.normal, sun));
        glColor3f(f.color.r * k, f.color.g * k, f.color.b * k);
        glBegin(GL_POLYGON);
        for (const auto& p : f.v) glVertex3f(p.x, p.y, p.z);
        glEnd();
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(0.12f, 0.1f, 0.1f);
    for (const Face& f : m.faces) {
        glBegin(GL_POLYGON);
        for (const auto& p : f.v) glVertex3f(p.x, p.y, p.z);
        glEnd();
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

// ------------------------------------------------------------------ the views
enum class Kind { Ortho, Oblique, Perspective };

struct ViewSpec {
    const char* mode;     // the mode's name
    const char* title;    // its label
    const char* how;      // how it is built
    Kind kind;
    glm::vec3 dir;        // from the object's centre towards the eye
    glm::vec3 up;
    bool look_parallel;   // perspective: look along -dir from an eye offset from the centre
    glm::vec3 offset;     // ... by this (in units of the radius)
    float oblique_length; // L of the shear (cavalier 1, cabinet 1/2)
};

const ViewSpec kViews[] = {
    {"front", "front elevation", "glOrtho, gluLookAt along -z", Kind::Ortho, {0, 0, 1}, {0, 1, 0}, false, {}, 0},
    {"top", "top view (plan)", "glOrtho, gluLookAt along -y", Kind::Ortho, {0, 1, 0}, {0, 0, -1}, false, {}, 0},
    {"side", "side elevation", "glOrtho, gluLookAt along -x", Kind::Ortho, {1, 0, 0}, {0, 1, 0}, false, {}, 0},
    {"isometric", "isometric", "glOrtho, eye on (1,1,1)", Kind::Ortho, {1, 1, 1}, {0, 1, 0}, false, {}, 0},
    {"dimetric", "dimetric", "glOrtho, eye on (1,0.55,1)", Kind::Ortho, {1, 0.55f, 1}, {0, 1, 0}, false, {}, 0},
    {"trimetric", "trimetric", "glOrtho, eye on (0.5,0.75,1)", Kind::Ortho, {0.5f, 0.75f, 1}, {0, 1, 0}, false, {},
     0},
    {"cavalier", "oblique: cavalier", "glOrtho * shear H(45 deg, L=1)", Kind::Oblique, {0, 0, 1}, {0, 1, 0}, false,
     {}, 1.0f},
    {"cabinet", "oblique: cabinet", "glOrtho * shear H(45 deg, L=1/2)", Kind::Oblique, {0, 0, 1}, {0, 1, 0}, false,
     {}, 0.5f},
    {"one-point", "one-point perspective", "glFrustum, view along -z", Kind::Perspective, {0, 0, 1}, {0, 1, 0},
     true, {1.3f, 0.9f, 0}, 0},
    {"two-point", "two-point perspective", "glFrustum, level view at 40 deg", Kind::Perspective,
     {0.643f, 0, 0.766f}, {0, 1, 0}, true, {0, 0.45f, 0}, 0},
    {"three-point", "three-point perspective", "glFrustum, looking down at a corner", Kind::Perspective,
     {0.62f, 0.7f, 0.9f}, {0, 1, 0}, false, {}, 0},
};
constexpr int kNumViews = int(sizeof kViews / sizeof kViews[0]);

// The shear of an oblique projection (Angel 5.x, H(theta, phi)), about the
// plane z_e = -depth through the object's centre: a point d behind that plane
// moves by L*d along (cos 45, sin 45).
glm::mat4 oblique_shear(float L, float depth) {
    const float a = glm::radians(45.0f);
    const float sx = -L * std::cos(a), sy = -L * std::sin(a);
    glm::mat4 h(1.0f);  // column-major, as glMultMatrixf wants it
    h[2][0] = sx;
    h[2][1] = sy;
    h[3][0] = sx * depth;
    h[3][1] = sy * depth;
    return h;
}

glm::mat4 turn_about(glm::vec3 c, float yaw, float pitch) {
    glm::mat4 t = glm::translate(glm::mat4(1), c);
    t = glm::rotate(t, glm::radians(pitch), glm::vec3(1, 0, 0));
    t = glm::rotate(t, glm::radians(yaw), glm::vec3(0, 1, 0));
    return glm::translate(t, -c);
}

// Draws `m` in view `v` into the current viewport of aspect `aspect`.
void draw_view(const Model& m, const ViewSpec& v, float aspect, const View& view) {
    const glm::vec3 c = (m.lo + m.hi) * 0.5f;
    const float R = glm::length(m.hi - m.lo) * 0.5f;
    const glm::vec3 dir = glm::normalize(v.dir);
    glm::vec3 eye, center;
    if (v.kind == Kind::Perspective) {
        const float dist = 2.6f * R;
        eye = c + dir * dist + v.offset * R;
        center = v.look_parallel ? eye - dir : c;
    } else {
        eye = c + dir * (3.0f * R);
        center = c;
    }
    const glm::mat4 look = glm::lookAt(eye, center, v.up);  // what gluLookAt will multiply
    const glm::mat4 turn = turn_about(c, view.yaw, view.pitch);
    const float depth = glm::length(eye - c);
    const glm::mat4 shear = v.kind == Kind::Oblique ? oblique_shear(v.oblique_length, depth) : glm::mat4(1);

    // The frame that holds the (turned) bounding box, for glOrtho / glFrustum.
    float x0 = 1e9f, x1 = -1e9f, y0 = 1e9f, y1 = -1e9f, zn = 1e9f, zf = -1e9f;
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 p(i & 1 ? m.hi.x : m.lo.x, i & 2 ? m.hi.y : m.lo.y, i & 4 ? m.hi.z : m.lo.z);
        glm::vec4 e = shear * look * turn * glm::vec4(p, 1);
        float px = e.x, py = e.y;
        if (v.kind == Kind::Perspective) {
            px = e.x / -e.z;  // on the plane z_e = -1
            py = e.y / -e.z;
        }
        x0 = std::min(x0, px);
        x1 = std::max(x1, px);
        y0 = std::min(y0, py);
        y1 = std::max(y1, py);
        zn = std::min(zn, -e.z);
        zf = std::max(zf, -e.z);
    }
    const float cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
    // 10% around the object, then room for the title above and the caption below.
    float hh = std::max((y1 - y0) / 2, (x1 - x0) / 2 / aspect) * 1.1f / 0.82f / view.zoom;
    const float hw = hh * aspect;

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (v.kind == Kind::Perspective) {
        const float n = std::max(0.05f * R, zn * 0.5f), f = zf * 1.5f;
        glFrustum((cx - hw) * n, (cx + hw) * n, (cy - hh) * n, (cy + hh) * n, n, f);
    } else {
        const float n = std::max(0.01f, zn - R), f = zf + R;
        glOrtho(cx - hw, cx + hw, cy - hh, cy + hh, n, f);
        if (v.kind == Kind::Oblique) glMultMatrixf(glm::value_ptr(shear));
    }
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(eye.x, eye.y, eye.z, center.x, center.y, center.z, v.up.x, v.up.y, v.up.z);
    if (view.yaw != 0 || view.pitch != 0) glMultMatrixf(glm::value_ptr(turn));
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_FLAT);
    draw_model(m);
    glDisable(GL_DEPTH_TEST);
}

class ViewsDemo : public Demo {
public:
    ViewsDemo() : house_(make_house()), temple_(make_temple()) {}
    const char* program() const override { return "glshim-views"; }
    const char* summary() const override {
        return "the classical views of a house and a temple: elevations, axonometric, oblique, perspective";
    }
    std::vector<std::string> modes() const override {
        std::vector<std::string> m{"all"};
        for (const auto& v : kViews) m.push_back(v.mode);
        return m;
    }
    void default_size(int& w, int& h) const override {
        w = mode == 0 ? 1280 : 640;
        h = mode == 0 ? 800 : 480;
    }
    std::string options_help() const override { return "  --object house|temple   (default house)\n"; }
    std::string keys_help() const override { return "  H house, T temple, O toggles the object\n"; }
    bool option(const std::string& name, const std::string& value, std::string& error) override {
        if (name != "object") return Demo::option(name, value, error);
        if (value != "house" && value != "temple") {
            error = "the object is house or temple";
            return false;
        }
        temple_on_ = value == "temple";
        return true;
    }
    bool key(int k) override {
        if (k == 'H') temple_on_ = false;
        else if (k == 'T') temple_on_ = true;
        else if (k == 'O') temple_on_ = !temple_on_;
        else return false;
        return true;
    }
    std::string status() const override { return temple_on_ ? "temple" : "house"; }

    void draw(const View& view) override {
        const Model& m = temple_on_ ? temple_ : house_;
        glViewport(0, 0, view.width, view.height);
        glClearColor(0.3f, 0.32f, 0.36f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        const Rgb paper{0.95f, 0.95f, 0.92f}, ink{0.1f, 0.12f, 0.3f}, grey{0.35f, 0.35f, 0.4f};
        std::vector<Rect> cells;
        std::vector<int> which;
        if (mode == 0) {
            cells = grid(Rect{0, 0, view.width, view.height}, 4, 3, 4);
            for (int i = 0; i < kNumViews; ++i) which.push_back(i);
        } else {
            cells = {Rect{0, 0, view.width, view.height}};
            which = {mode - 1};
        }
        for (size_t i = 0; i < which.size(); ++i) {
            begin_panel(cells[i], paper);
            draw_view(m, kViews[which[i]], cells[i].aspect(), view);
        }
        if (mode == 0) begin_panel(cells[11], Rgb{0.2f, 0.22f, 0.28f});
        begin_overlay(view.width, view.height);
        for (size_t i = 0; i < which.size(); ++i) {
            const ViewSpec& v = kViews[which[i]];
            const std::string title = mode == 0 ? std::string(v.title) : m.name + ": " + v.title;
            panel_title(cells[i], title, ink, paper);
            panel_caption(cells[i], v.how, grey, paper);
        }
        if (mode == 0) {
            const Rect& r = cells[11];
            const float cap = label_size(r);
            const std::string text = "the classical views\nof a " + m.name +
                                     "\n\nbuilt from glOrtho,\nglFrustum, gluLookAt\nand glMultMatrix";
            draw_text(text, float(r.x) + cap, float(r.y + r.h) - cap * 2.5f, cap, Rgb{1, 0.95f, 0.7f});
        }
        end_overlay();
    }

private:
    Model house_, temple_;
    bool temple_on_ = false;
};

}  // namespace

int main(int argc, char** argv) {
    ViewsDemo demo;
    return run_demo(demo, argc, argv);
}
