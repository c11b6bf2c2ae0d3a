#include "environment.h"

#include <algorithm>
#include <cmath>

namespace glshim_demo {

namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kPillarRing = 10.0f;  // radius of the circle of pillars
constexpr int kPillars = 12;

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
        {0.85f, 0.18f, 0.15f}, {0.95f, 0.62f, 0.12f}, {0.92f, 0.86f, 0.2f},  {0.3f, 0.7f, 0.25f},
        {0.15f, 0.6f, 0.65f},  {0.2f, 0.35f, 0.85f},  {0.55f, 0.25f, 0.75f}, {0.9f, 0.4f, 0.6f},
        {0.96f, 0.5f, 0.32f},  {0.25f, 0.5f, 0.95f},  {0.65f, 0.8f, 0.2f},   {0.85f, 0.3f, 0.45f},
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
        const float y = d.y * pillar_dist;                                        // height where the ray meets the ring
        const float az = std::atan2(d.z, d.x) / (2 * kPi) * float(kPillars * 2);  // half-steps
        const int slot = int(std::floor(az));
        const float u = az - float(slot);
        if (y < 2.6f && (slot % 2 == 0) && u > 0.15f && u < 0.85f) {
            // A round pillar, lit from the sun's side.
            const float across = (u - 0.5f) / 0.35f;  // -1..1
            const glm::vec3 n = glm::normalize(glm::vec3(-d.x, 0, -d.z) / horiz * std::sqrt(1 - across * across) +
                                               glm::vec3(-d.z, 0, d.x) / horiz * across);
            const float lit = 0.45f + 0.55f * std::max(0.0f, glm::dot(n, sun_dir()));
            glm::vec3 c = pillar_color(slot / 2) * lit;
            if (y > 2.35f) c = glm::vec3(0.9f, 0.88f, 0.82f) * lit;  // the capital
            return c;
        }
    }
    if (d.y >= 0) return sky(d);
    // The ground: a checkerboard of 2-unit squares in soft colours, inside a
    // meadow beyond radius 6, fading into the haze (so the squares do not
    // shrink to a few texels towards the horizon: the spheres would show an
    // undersampled signal there).
    const glm::vec3 p = d * ground_dist;
    const bool dark = (int(std::floor(p.x / 2)) + int(std::floor(p.z / 2))) & 1;
    glm::vec3 c = dark ? glm::vec3(0.42f, 0.34f, 0.28f) : glm::vec3(0.8f, 0.74f, 0.62f);
    const float r = std::sqrt(p.x * p.x + p.z * p.z);
    if (r > 6.0f) c = glm::vec3(0.3f, 0.48f, 0.24f) * (0.9f + 0.2f * fractal_noise(p.x, p.z, 256, 2, 67));
    const float haze = 1.0f - std::exp(-ground_dist * 0.12f);
    return glm::mix(c, kHorizon, haze);
}

namespace {

// The texel's colour: the average of 4 x 4 samples over a square 3 texels
// wide around its centre (a slight blur: no edge in the image is sharper
// than about three texels, so where the spheres minify the map a sub-pixel
// difference in the interpolated coordinates changes a colour little).
template <class Direction>
void supersample(Image& im, int i, int j, Direction direction) {
    glm::vec3 sum(0);
    for (int b = 0; b < 4; ++b)
        for (int a = 0; a < 4; ++a)
            sum += environment(direction((float(i) + 0.5f + (float(a) - 1.5f) * 0.8f) / float(im.w),
                                         (float(j) + 0.5f + (float(b) - 1.5f) * 0.8f) / float(im.h)));
    sum /= 16.0f;
    im.set(i, j, sum.r, sum.g, sum.b);
}

}  // namespace

Image sphere_map_image(int size) {
    Image im(size, size);
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i)
            supersample(im, i, j, [](float s, float t) {
                float x = 2 * s - 1, y = 2 * t - 1;
                const float rr = x * x + y * y;
                if (rr > 1) {  // outside the disc: the rim's colour
                    const float k = 1 / std::sqrt(rr);
                    x *= k;
                    y *= k;
                }
                const float z = std::sqrt(std::max(0.0f, 1 - x * x - y * y));
                return glm::normalize(glm::vec3(2 * z * x, 2 * z * y, 2 * z * z - 1));
            });
    return im;
}

Image cube_face_image(int face, int size) {
    Image im(size, size);
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i)
            supersample(im, i, j, [face](float s, float t) {
                const float sc = 2 * s - 1, tc = 2 * t - 1;
                glm::vec3 d;
                switch (face) {  // table 3.19 solved for the direction
                    case 0: d = {1, -tc, -sc}; break;
                    case 1: d = {-1, -tc, sc}; break;
                    case 2: d = {sc, 1, tc}; break;
                    case 3: d = {sc, -1, -tc}; break;
                    case 4: d = {sc, -tc, 1}; break;
                    default: d = {-sc, -tc, -1}; break;
                }
                return glm::normalize(d);
            });
    return im;
}

}  // namespace glshim_demo
