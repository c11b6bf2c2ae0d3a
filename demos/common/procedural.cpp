#include "procedural.h"

#include <algorithm>
#include <cmath>

namespace glshim_demo {

namespace {

float clamp01(float v) { return std::min(1.0f, std::max(0.0f, v)); }
float smooth(float t) { return t * t * (3 - 2 * t); }
float mix(float a, float b, float t) { return a + (b - a) * t; }
int wrap(int i, int n) { return ((i % n) + n) % n; }

uint32_t hash(uint32_t x, uint32_t y, uint32_t seed) {
    uint32_t h = x * 0x8da6b343u ^ y * 0xd8163841u ^ seed * 0xcb1ab31fu;
    h ^= h >> 13;
    h *= 0x5bd1e995u;
    h ^= h >> 15;
    return h;
}

// A random number in [0, 1) for a lattice point.
float rand01(int x, int y, uint32_t seed) { return float(hash(uint32_t(x), uint32_t(y), seed) >> 8) / 16777216.0f; }

}  // namespace

void Image::set(int x, int y, float r, float g, float b, float a) {
    uint8_t* p = &rgba[(size_t(y) * size_t(w) + size_t(x)) * 4];
    p[0] = uint8_t(std::lround(clamp01(r) * 255));
    p[1] = uint8_t(std::lround(clamp01(g) * 255));
    p[2] = uint8_t(std::lround(clamp01(b) * 255));
    p[3] = uint8_t(std::lround(clamp01(a) * 255));
}

float value_noise(float x, float y, int period, uint32_t seed) {
    const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    const float fx = smooth(x - float(x0)), fy = smooth(y - float(y0));
    auto v = [&](int i, int j) { return rand01(wrap(i, period), wrap(j, period), seed); };
    return mix(mix(v(x0, y0), v(x0 + 1, y0), fx), mix(v(x0, y0 + 1), v(x0 + 1, y0 + 1), fx), fy);
}

float fractal_noise(float x, float y, int period, int octaves, uint32_t seed) {
    float sum = 0, amp = 0.5f, norm = 0;
    for (int o = 0; o < octaves; ++o) {
        sum += amp * value_noise(x, y, period, seed + uint32_t(o) * 101u);
        norm += amp;
        x *= 2;
        y *= 2;
        period *= 2;
        amp *= 0.5f;
    }
    return sum / norm;
}

Image bricks_image(int size, int rows, int per_row) {
    Image im(size, size);
    const float row_h = float(size) / float(rows), brick_w = float(size) / float(per_row);
    const float mortar = std::max(1.0f, float(size) / 64.0f);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float fy = float(y) + 0.5f;
            const int row = int(fy / row_h);
            const float fx = float(x) + 0.5f + (row % 2 ? brick_w / 2 : 0.0f);
            const int col = int(fx / brick_w) % per_row;
            const float in_y = fy - float(row) * row_h, in_x = fx - std::floor(fx / brick_w) * brick_w;
            const float n = fractal_noise(float(x) / 8, float(y) / 8, size / 8, 3, 7);
            const float d = std::min(std::min(in_x, brick_w - in_x), std::min(in_y, row_h - in_y));
            if (d < mortar) {  // mortar: light grey, a little rough
                const float m = 0.68f + 0.14f * n;
                im.set(x, y, m, m * 0.97f, m * 0.92f);
                continue;
            }
            // Each brick its own shade of red-brown; darker towards its edges.
            const float k = rand01(col, row, 3);
            const float edge = std::min(1.0f, (d - mortar) / (mortar * 1.5f));
            const float shade = (0.78f + 0.22f * edge) * (0.8f + 0.35f * n);
            im.set(x, y, (0.62f + 0.16f * k) * shade, (0.26f + 0.08f * k) * shade, (0.18f + 0.05f * k) * shade);
        }
    return im;
}

Image bricks_normal_map(int size, int rows, int per_row) {
    const float row_h = float(size) / float(rows), brick_w = float(size) / float(per_row);
    const float mortar = std::max(1.0f, float(size) / 64.0f), bevel = mortar * 3.5f;
    // The height field, in texels: 0 in the mortar, up to 3 on a brick.
    std::vector<float> height(size_t(size) * size_t(size));
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float fy = float(y) + 0.5f;
            const int row = int(fy / row_h);
            const float fx = float(x) + 0.5f + (row % 2 ? brick_w / 2 : 0.0f);
            const float in_y = fy - float(row) * row_h, in_x = fx - std::floor(fx / brick_w) * brick_w;
            const float d = std::min(std::min(in_x, brick_w - in_x), std::min(in_y, row_h - in_y));
            const float rise = smooth(clamp01((d - mortar) / bevel));
            const float rough = fractal_noise(float(x) / 4, float(y) / 4, size / 4, 3, 71);
            height[size_t(y) * size_t(size) + size_t(x)] = 3.0f * rise + 0.6f * rough;
        }
    Image im(size, size);
    auto h = [&](int x, int y) { return height[size_t(wrap(y, size)) * size_t(size) + size_t(wrap(x, size))]; };
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float dx = (h(x + 1, y) - h(x - 1, y)) / 2, dy = (h(x, y + 1) - h(x, y - 1)) / 2;
            const float len = std::sqrt(dx * dx + dy * dy + 1);
            im.set(x, y, (-dx / len + 1) / 2, (-dy / len + 1) / 2, (1 / len + 1) / 2);
        }
    return im;
}

Image roof_tiles_image(int size, int rows, int per_row, float r, float g, float b) {
    Image im(size, size);
    const float row_h = float(size) / float(rows), tile_w = float(size) / float(per_row);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float fy = float(y) + 0.5f;
            const int row = int(fy / row_h);
            const float fx = float(x) + 0.5f + (row % 2 ? tile_w / 2 : 0.0f);
            const int col = int(fx / tile_w) % per_row;
            const float v = (fy - float(row) * row_h) / row_h;                 // 0 at the tile's lower edge
            const float u = (fx - std::floor(fx / tile_w) * tile_w) / tile_w;  // 0..1 across it
            const float n = fractal_noise(float(x) / 6, float(y) / 6, size / 6, 3, 11);
            const float k = 0.85f + 0.3f * rand01(col, row, 5);
            // Lighter at the lower (exposed) edge, in the shadow of the row
            // above at the top; a dark joint between tiles of a row.
            float shade = 0.62f + 0.45f * (1.0f - v);
            if (v > 0.86f) shade *= 0.55f;
            if (v < 0.06f) shade *= 0.75f;
            const float joint = std::min(u, 1.0f - u) * tile_w;
            if (joint < 1.0f) shade *= 0.45f;
            shade *= k * (0.85f + 0.3f * n);
            im.set(x, y, r * shade, g * shade, b * shade);
        }
    return im;
}

Image planks_image(int w, int h, int planks) {
    Image im(w, h);
    const float plank_w = float(w) / float(planks);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float fx = float(x) + 0.5f;
            const int p = int(fx / plank_w);
            const float u = fx - float(p) * plank_w;
            // Grain: rings bent by noise, stretched along the board.
            const float n = fractal_noise(fx / 6, float(y) / 24, std::max(1, w / 6), 3, 17 + uint32_t(p));
            const float ring = 0.5f + 0.5f * std::sin((fx * 0.9f + n * 9.0f + float(p) * 3.1f));
            const float k = 0.85f + 0.25f * rand01(p, 0, 19);
            float shade = k * (0.75f + 0.25f * ring);
            if (u < 1.0f || u > plank_w - 1.0f) shade *= 0.35f;  // the joints
            im.set(x, y, 0.52f * shade, 0.32f * shade, 0.16f * shade);
        }
    return im;
}

Image window_image(int size) {
    Image im(size, size);
    const float s = float(size);
    const float frame = s * 0.1f, bar = s * 0.035f;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float fx = float(x) + 0.5f, fy = float(y) + 0.5f;
            const bool in_frame = fx < frame || fy < frame || fx > s - frame || fy > s - frame;
            const bool in_bar = std::fabs(fx - s / 2) < bar || std::fabs(fy - s * 0.56f) < bar;
            if (in_frame || in_bar) {
                const float k = in_frame ? 0.92f : 0.86f;
                im.set(x, y, k, k, k * 0.96f);
                continue;
            }
            // The panes: the sky reflected, light at the top; a glint.
            const float t = fy / s;
            const float glint = std::fabs(fx - fy * 0.9f - s * 0.15f) < s * 0.05f ? 0.25f : 0.0f;
            im.set(x, y, 0.18f + 0.4f * t + glint, 0.3f + 0.45f * t + glint, 0.45f + 0.45f * t + glint);
        }
    return im;
}

Image grass_image(int size) {
    Image im(size, size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float n = fractal_noise(float(x) / 16, float(y) / 16, size / 16, 4, 23);
            const float fine = value_noise(float(x) / 1.5f, float(y) / 3.0f, int(float(size) / 1.5f), 29);
            const float k = 0.55f + 0.5f * n + 0.25f * (fine - 0.5f);
            im.set(x, y, 0.24f * k, 0.46f * k, 0.16f * k);
        }
    return im;
}

Image cobbles_image(int size, int cells) {
    Image im(size, size);
    const float cell = float(size) / float(cells);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float px = (float(x) + 0.5f) / cell, py = (float(y) + 0.5f) / cell;
            const int cx = int(std::floor(px)), cy = int(std::floor(py));
            // The two nearest jittered cell points (periodic).
            float d1 = 1e9f, d2 = 1e9f;
            int best = 0;
            for (int j = -1; j <= 1; ++j)
                for (int i = -1; i <= 1; ++i) {
                    const int gx = cx + i, gy = cy + j;
                    const int wx = wrap(gx, cells), wy = wrap(gy, cells);
                    const float ox = float(gx) + 0.2f + 0.6f * rand01(wx, wy, 31);
                    const float oy = float(gy) + 0.2f + 0.6f * rand01(wx, wy, 37);
                    const float d = std::hypot(px - ox, py - oy);
                    if (d < d1) {
                        d2 = d1;
                        d1 = d;
                        best = wy * cells + wx;
                    } else if (d < d2)
                        d2 = d;
                }
            const float edge = d2 - d1;  // 0 on the border between two stones
            const float n = fractal_noise(float(x) / 5, float(y) / 5, size / 5, 2, 41);
            const float k = 0.8f + 0.3f * rand01(best, 0, 43);
            float shade = k * (0.8f + 0.25f * n) * (0.7f + 0.3f * clamp01(edge * 4.0f));
            if (edge < 0.09f) shade = 0.22f + 0.1f * n;  // the joints
            im.set(x, y, 0.6f * shade, 0.57f * shade, 0.52f * shade);
        }
    return im;
}

Image marble_image(int size) {
    Image im(size, size);
    const float pi = 3.14159265358979f;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float u = (float(x) + 0.5f) / float(size), v = (float(y) + 0.5f) / float(size);
            const float n = fractal_noise(u * 4, v * 4, 4, 5, 53);
            // Veins: where a sine of the (diagonal, periodic) position bent by
            // the noise crosses zero.
            const float vein = std::fabs(std::sin(2 * pi * (u + v) + n * 7.0f));
            const float k = 0.86f + 0.1f * n - 0.42f * std::pow(1.0f - vein, 10.0f);
            im.set(x, y, k, k * 0.99f, k * 0.96f);
        }
    return im;
}

Image checker_image(int size, int squares, const float a[3], const float b[3]) {
    Image im(size, size);
    const int sq = size / squares;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float* c = ((x / sq) + (y / sq)) % 2 ? b : a;
            im.set(x, y, c[0], c[1], c[2]);
        }
    return im;
}

}  // namespace glshim_demo
