// Texture images made in code (no image files) for glshim-textures: tileable
// value noise and the materials built on it. Every image is RGBA8, rows
// bottom to top (row 0 is t = 0, as glTexImage2D takes it), tileable in s and
// t (so GL_REPEAT shows no seam), and the same bytes on every run (a hash,
// not rand()). No GL here.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace glshim_demo {

struct Image {
    int w = 0, h = 0;
    std::vector<uint8_t> rgba;  // w * h * 4

    Image() = default;
    Image(int w_, int h_) : w(w_), h(h_), rgba(size_t(w_) * size_t(h_) * 4, 255) {}
    void set(int x, int y, float r, float g, float b, float a = 1.0f);
};

// Tileable value noise in [0, 1]: a lattice of `period` x `period` random
// values (wrapping), smoothly interpolated; (x, y) in lattice units.
float value_noise(float x, float y, int period, uint32_t seed);
// Octaves of value_noise (period doubling each octave), in [0, 1].
float fractal_noise(float x, float y, int period, int octaves, uint32_t seed);

// Red-brown bricks in light mortar, `rows` courses of `per_row` bricks,
// every other course offset by half a brick.
Image bricks_image(int size, int rows, int per_row);
// The normal map of bricks_image(size, rows, per_row) for DOT3 bump mapping:
// the bricks stand out of the mortar with bevelled edges and a rough face;
// each texel is the unit normal n of that height field (z out of the wall)
// stored as (n + 1) / 2, as GL_DOT3_RGB expects it (GL 1.5 section 3.8.13).
Image bricks_normal_map(int size, int rows, int per_row);
// Slate roof tiles: `rows` overlapping rows of `per_row` tiles, offset by
// half a tile, each darker under the row above it.
Image roof_tiles_image(int size, int rows, int per_row, float r, float g, float b);
// Vertical wooden planks (a door): `planks` boards with grain and dark joints.
Image planks_image(int w, int h, int planks);
// A window: a white frame and a cross of glazing bars round four panes that
// reflect the sky (light at the top, dark below, a diagonal glint).
Image window_image(int size);
// Grass: greens in fractal noise.
Image grass_image(int size);
// Cobblestones: rounded stones (a periodic cellular pattern) in dark joints.
Image cobbles_image(int size, int cells);
// White marble with grey veins.
Image marble_image(int size);
// A checkerboard of `squares` x `squares` squares in colours a and b.
Image checker_image(int size, int squares, const float a[3], const float b[3]);

}  // namespace glshim_demo
