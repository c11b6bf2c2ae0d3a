#include "environment.h"

#include <algorithm>
#include <cmath>

namespace glshim_demo {

namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kPillarRing = 8.0f;  // radius of the circle of pillars
constexpr int kPillars = 10;

const glm::vec3 kHorizon(0.86f, 0.88f, 0.9f), kZenith(0.16f, 0.36f, 0.74f);

glm::vec3 sun_dir() { return glm::normalize(glm::vec3(-0.45f, 0.55f, -0.7f)); }

glm::vec3 sky(const glm::vec3& d) {
    const float up = std::max(0.0f, d.y);
    glm::vec3 c = glm::mix(kHorizon, kZenith, std::pow(up, 0.6f));
    // Soft clouds: noise on the sky dome, projected onto a plane overhead.
    if (d.y > 0.02f) {
        const float px = d.x / (d.y + 0.15f), pz = d.z / (d.y + 0.15f);
        const float n = fractal_noise(px * 1.5f + 40, pz * 1.5f + 40, 64, 4, 61);
        const float cloud = std::clamp((n - 0.52f) * 3.5f, 0.0f, 1.0f) * std::min(1.0f, d.y * 6);
        c = glm::mix(c, glm::vec3(0.97f, 0.97f, 0.98f), cloud * 0.85f);
    }
    const float s = glm::dot(d, sun_dir());
    if (s > 0.9985f) return glm::vec3(1.0f, 0.98f, 0.86f);
    c += glm::vec3(1.0f, 0.85f, 0.55f) * (0.45f * std::pow(std::max(0.0f, s), 60.0f));
    return glm::min(c, glm::vec3(1));
}

glm::vec3 pillar_color(int i) {
    static const glm::vec3 c[kPillars] = {
        {0.85f, 0.18f, 0.15f}, {0.95f, 0.62f, 0.12f}, {0.92f, 0.86f, 0.2f}, {0.3f, 0.7f, 0.25f},
        {0.15f, 0.6f, 0.65f},  {0.2f, 0.35f, 0.85f},  {0.55f, 0.25f, 0.75f}, {0.9f, 0.4f, 0.6f},
        {0.95f, 0.95f, 0.95f}, {0.25f, 0.25f, 0.28f},
    };
    return c[((i % kPillars) + kPillars) % kPillars];
}

}  // namespace

glm::vec3 environment(const glm::vec3& d) {
    const float horiz = std::sqrt(d.x * d.x + d.z * d.z);
    // The ground plane y = -1, if the ray meets it before the pillars.
    const float ground_dist = d.y < 0 ? -1.0f / d.y : 1e9f;  // along the ray
    const float pillar_dist = horiz > 1e-6f ? kPillarRing / horiz : 1e9f;
    if (pillar_dist < ground_dist) {
        const float y = d.y * pillar_dist;  // height where the ray meets the ring
        const float az = std::atan2(d.z, d.x) / (2 * kPi) * float(kPillars * 2);  // half-steps
        const int slot = int(std::floor(az));
        const float u = az - float(slot);
        if (y < 3.2f && (slot % 2 == 0) && u > 0.15f && u < 0.85f) {
            // A round pillar, lit from the sun's side.
            const float across = (u - 0.5f) / 0.35f;  // -1..1
            const glm::vec3 n = glm::normalize(glm::vec3(-d.x, 0, -d.z) / horiz * std::sqrt(1 - across * across) +
                                               glm::vec3(-d.z, 0, d.x) / horiz * across);
            const float lit = 0.45f + 0.55f * std::max(0.0f, glm::dot(n, sun_dir()));
            glm::vec3 c = pillar_color(slot / 2) * lit;
            if (y > 2.9f) c = glm::vec3(0.9f, 0.88f, 0.82f) * lit;  // the capital
            return c;
        }
    }
    if (d.y >= 0) return sky(d);
    // The ground: a checkerboard of 1-unit squares, fading into the haze.
    const glm::vec3 p = d * ground_dist;
    const bool dark = (int(std::floor(p.x)) + int(std::floor(p.z))) & 1;
    glm::vec3 c = dark ? glm::vec3(0.28f, 0.22f, 0.18f) : glm::vec3(0.86f, 0.8f, 0.68f);
    // Shade: the pillars' ring area darker grass beyond radius 6.
    const float r = std::sqrt(p.x * p.x + p.z * p.z);
    if (r > 6.0f) c = glm::vec3(0.3f, 0.48f, 0.24f) * (0.85f + 0.3f * fractal_noise(p.x, p.z, 256, 3, 67));
    const float haze = 1.0f - std::exp(-ground_dist * 0.05f);
    return glm::mix(c, kHorizon, haze);
}

Image sphere_map_image(int size) {
    Image im(size, size);
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            float x = 2 * (float(i) + 0.5f) / float(size) - 1, y = 2 * (float(j) + 0.5f) / float(size) - 1;
            const float rr = x * x + y * y;
            if (rr > 1) {  // outside the disc: the rim's colour
                const float k = 1 / std::sqrt(rr);
                x *= k;
                y *= k;
            }
            const float z = std::sqrt(std::max(0.0f, 1 - x * x - y * y));
            const glm::vec3 r(2 * z * x, 2 * z * y, 2 * z * z - 1);
            const glm::vec3 c = environment(glm::normalize(r));
            im.set(i, j, c.r, c.g, c.b);
        }
    return im;
}

Image cube_face_image(int face, int size) {
    Image im(size, size);
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            const float sc = 2 * (float(i) + 0.5f) / float(size) - 1, tc = 2 * (float(j) + 0.5f) / float(size) - 1;
            glm::vec3 d;
            switch (face) {  // table 3.19 solved for the direction
                case 0: d = {1, -tc, -sc}; break;
                case 1: d = {-1, -tc, sc}; break;
                case 2: d = {sc, 1, tc}; break;
                case 3: d = {sc, -1, -tc}; break;
                case 4: d = {sc, -tc, 1}; break;
                default: d = {-sc, -tc, -1}; break;
            }
            const glm::vec3 c = environment(glm::normalize(d));
            im.set(i, j, c.r, c.g, c.b);
        }
    return im;
}

}  // namespace glshim_demo
