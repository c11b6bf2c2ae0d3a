// The polygon models of the viewing demos (Angel, chapter 5): a house and a
// Greek temple as lists of convex, outward-facing faces with one normal and
// one colour each. glshim-views draws them in its eleven classical views;
// glshim-fog puts the house in fog, with translucent windows.
#pragma once
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace glshim_demo {

// What a face of the house belongs to (Face::part).
enum Part : int {
    kPartWall = 0,
    kPartRoof,
    kPartDoor,
    kPartGlass,  // the window panes
    kPartChimney,
};

struct Face {
    std::vector<glm::vec3> v;  // counter-clockwise seen from outside
    glm::vec3 normal;
    glm::vec3 color;
    int part = 0;  // what the face belongs to (Part), for demos that treat parts differently
};

struct Model {
    std::string name;
    std::vector<Face> faces;
    glm::vec3 lo{1e9f}, hi{-1e9f};  // bounding box

    // A convex polygon; turned so that its normal points away from `inside`.
    void face(std::vector<glm::vec3> v, glm::vec3 color, glm::vec3 inside, int part = 0) {
        glm::vec3 n(0);
        for (size_t i = 0; i < v.size(); ++i) {  // Newell's method
            const glm::vec3 &a = v[i], &b = v[(i + 1) % v.size()];
            n += glm::vec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
        }
        glm::vec3 c(0);
        for (const auto& p : v) c += p;
        c /= float(v.size());
        if (glm::dot(n, c - inside) < 0) {
            std::reverse(v.begin(), v.end());
            n = -n;
        }
        for (const auto& p : v) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        faces.push_back(Face{std::move(v), glm::normalize(n), color, part});
    }

    void box(glm::vec3 a, glm::vec3 b, glm::vec3 color, int part = 0) {
        const glm::vec3 c = (a + b) * 0.5f;
        auto P = [&](int i) { return glm::vec3(i & 1 ? b.x : a.x, i & 2 ? b.y : a.y, i & 4 ? b.z : a.z); };
        const int q[6][4] = {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
        for (const auto& f : q) face({P(f[0]), P(f[1]), P(f[2]), P(f[3])}, color, c, part);
    }

    // The polygon `xy` (convex, in the x-y plane) extruded from z0 to z1;
    // `side_color(i)` colours the side on edge i -> i+1.
    template <class SideColor>
    void prism_z(const std::vector<glm::vec2>& xy, float z0, float z1, glm::vec3 end_color, SideColor side_color) {
        glm::vec3 c(0);
        for (const auto& p : xy) c += glm::vec3(p, (z0 + z1) / 2);
        c /= float(xy.size());
        std::vector<glm::vec3> front, back;
        for (const auto& p : xy) {
            front.push_back(glm::vec3(p, z1));
            back.push_back(glm::vec3(p, z0));
        }
        face(front, end_color, c);
        face(back, end_color, c);
        for (size_t i = 0; i < xy.size(); ++i) {
            const size_t j = (i + 1) % xy.size();
            face({front[i], back[i], back[j], front[j]}, side_color(i), c);
        }
    }

    void column(glm::vec3 base, float r, float h, int sides, glm::vec3 color) {
        const float pi = 3.14159265358979f;
        std::vector<glm::vec3> bottom, top;
        for (int i = 0; i < sides; ++i) {
            const float a = 2 * pi * (float(i) + 0.5f) / float(sides);
            bottom.push_back(base + glm::vec3(r * std::cos(a), 0, r * std::sin(a)));
            top.push_back(base + glm::vec3(r * std::cos(a), h, r * std::sin(a)));
        }
        const glm::vec3 c = base + glm::vec3(0, h / 2, 0);
        face(bottom, color, c);
        face(top, color, c);
        for (int i = 0; i < sides; ++i) {
            const int j = (i + 1) % sides;
            face({bottom[size_t(i)], bottom[size_t(j)], top[size_t(j)], top[size_t(i)]}, color, c);
        }
    }
};

// The house: a gabled body 4 x 3.7 x 3.2 (x from -2 to 2, y from 0, z from
// -1.6 to 1.6, the front at +z), a door and two windows at the front, a window
// on each side, a chimney.
Model make_house();
// The temple: three steps, a peristyle of 6 x 9 columns, the cella, the
// entablature and a pediment roof.
Model make_temple();

}  // namespace glshim_demo
