// glshim-sampler-bench: the texture sample functions alone (texture/), in ns
// per fragment of thread CPU time, over the 8x8 blocks of a 1024x768 screen: a 256x256 RGBA8
// texture magnified (GL_LINEAR, the textured-fill scene's sampler) and the same
// with a full mipmap chain minified (GL_LINEAR_MIPMAP_LINEAR, derivatives of a
// receding plane). Figures only; nothing is asserted.
#include <algorithm>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <memory>

#include "texture/texture.h"

using namespace glshim::texture;

namespace {

ImagePtr image(int w, int h) {
    auto im = std::make_shared<Image>();
    im->width = w;
    im->height = h;
    im->internal_format = GL_RGBA8;
    im->texels.resize(size_t(w) * size_t(h));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) im->texels[size_t(y * w + x)] = uint32_t(x * 7 + y * 13) * 2654435761u;
    return im;
}

double run(const Sampler& smp, bool minified, int frames) {
    alignas(32) float s[64], t[64], r[64] = {}, dsdx[64], dsdy[64], dtdx[64], dtdy[64], zero[64] = {};
    alignas(32) float out[4][64];
    double sink = 0;
    timespec c0{}, c1{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c0);
    for (int f = 0; f < frames; ++f)
        for (int by = 0; by < 768; by += 8)
            for (int bx = 0; bx < 1024; bx += 8) {
                for (int l = 0; l < 64; ++l) {
                    const float x = float(bx + (l & 7)) + 0.5f, y = float(by + (l >> 3)) + 0.5f;
                    if (!minified) {  // the texture over the screen: 1/4 texel per pixel
                        s[l] = x / 1024.0f;
                        t[l] = y / 768.0f;
                        dsdx[l] = dtdy[l] = 0;
                    } else {  // a receding plane: the scale grows with y
                        const float q = 1.0f + 15.0f * y / 768.0f;
                        s[l] = 4.0f * x / 1024.0f * q;
                        t[l] = 8.0f * y / 768.0f * q;
                        dsdx[l] = 4.0f * q / 1024.0f;
                        dtdy[l] = 8.0f * q * q / 768.0f;
                    }
                    dsdy[l] = dtdx[l] = 0;
                }
                SampleInput in;
                in.s = s;
                in.t = t;
                in.r = r;
                if (smp.needs_derivatives) {
                    in.dsdx = dsdx; in.dsdy = dsdy; in.dtdx = dtdx; in.dtdy = dtdy; in.drdx = zero; in.drdy = zero;
                }
                in.mask = ~uint64_t(0);
                smp.sample(smp, in, out);
                sink += out[0][5] + out[3][60];
            }
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c1);
    const double ns = double(c1.tv_sec - c0.tv_sec) * 1e9 + double(c1.tv_nsec - c0.tv_nsec);
    if (sink < -1) std::puts("");
    return ns / (double(frames) * 1024.0 * 768.0);
}

}  // namespace

int main() {
    TextureObject lin;
    lin.params.min_filter = lin.params.mag_filter = GL_LINEAR;
    lin.levels[0][0] = image(256, 256);
    auto a = make_sampler(lin);
    TextureObject tri;
    tri.params.min_filter = GL_LINEAR_MIPMAP_LINEAR;
    tri.params.mag_filter = GL_LINEAR;
    for (int k = 0; k <= 8; ++k) tri.levels[0][size_t(k)] = image(256 >> k, 256 >> k);
    auto b = make_sampler(tri);
    // The GL defaults (NEAREST_MIPMAP_LINEAR / LINEAR): the generic path.
    TextureObject def = tri;
    def.params.min_filter = GL_NEAREST_MIPMAP_LINEAR;
    auto d = make_sampler(def);
    const int frames = 20;
    // The loop's own cost (coordinates, the call) with a function that only writes.
    Sampler empty = *a;
    empty.sample = [](const Sampler&, const SampleInput& in, float out[4][64]) {
        for (int c = 0; c < 4; ++c)
            for (int l = in.l0; l < in.l1; ++l) out[c][l] = in.s[l];
    };
    run(empty, false, 2);
    std::printf("%-50s %6.2f ns/fragment\n", "(the loop alone, magnified)", run(empty, false, frames));
    std::printf("%-50s %6.2f ns/fragment\n", "(the loop alone, minified)", run(empty, true, frames));
    run(*a, false, 2);
    std::printf("%-50s %6.2f ns/fragment\n", a->name.c_str(),
                run(*a, false, frames));
    run(*b, true, 2);
    std::printf("%-50s %6.2f ns/fragment\n", b->name.c_str(), run(*b, true, frames));
    run(*d, true, 2);
    std::printf("%-50s %6.2f ns/fragment\n", d->name.c_str(), run(*d, true, frames));
    return 0;
}
