// Texture memory owned safely (issue 10 point 6), through the public GL /
// OSMesa API, written to run under the sanitizer build (label sanitize) as
// well as the normal one (label unit):
//
//  a. a texture deleted in one context of a share group while bound and
//     drawn in another (3.8.12: the name is freed at once, the other
//     context's binding stays usable until it unbinds; then the object and
//     its images are freed), also with the other context on its own thread;
//  b. a level re-specified (glTexImage2D, glTexSubImage2D,
//     glCopyTexSubImage2D, glTexParameter, glDeleteTextures of the bound
//     texture, GL_GENERATE_MIPMAP) while earlier draws of the frame are
//     still queued for, or being rasterized by, the worker threads
//     (GLSHIM_THREADS=2, more primitives than one scene holds so that the
//     first scene is handed to the pool before the change): every draw shows
//     the texture as it was when the draw was issued;
//  c. images larger than memory allows, at the largest sizes the proxies
//     accept, under an address-space limit in a forked child:
//     GL_OUT_OF_MEMORY, the previous image of the level unchanged, later
//     draws fine, no abort.
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>
#include <malloc.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
// The sanitizer run time's allocator statistics (GCC ships no header for it).
extern "C" size_t __sanitizer_get_current_allocated_bytes();
#endif

#include "gl_fixture.h"

namespace glshim_test {
namespace {

constexpr RGBA kRed{255, 0, 0, 255}, kGreen{0, 255, 0, 255}, kBlue{0, 0, 255, 255}, kWhite{255, 255, 255, 255},
    kYellow{255, 255, 0, 255}, kBlack{0, 0, 0, 0};

// Bytes the process has allocated and not freed (the sanitizer's allocator
// under AddressSanitizer, glibc's otherwise: heap plus mmapped blocks).
size_t allocated_bytes() {
#if defined(__SANITIZE_ADDRESS__)
    return __sanitizer_get_current_allocated_bytes();
#else
    const struct mallinfo2 mi = mallinfo2();
    return mi.uordblks + mi.hblkhd;
#endif
}

// The raster threads of contexts created from now on (README: GLSHIM_THREADS).
void use_two_raster_threads() { setenv("GLSHIM_THREADS", "2", 1); }

RGBA read_pixel(int x, int y) {
    RGBA c;
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &c);
    return c;
}

void window_ortho(int w, int h) {
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

// A quad over window [x0, x1) x [y0, y1) with texture coordinates (s0, t0) -
// (s1, t1); glColor white, so GL_MODULATE shows the texel itself.
void quad(float x0, float y0, float x1, float y1, float s0 = 0, float t0 = 0, float s1 = 1, float t1 = 1) {
    glColor4f(1, 1, 1, 1);
    glBegin(GL_QUADS);
    glTexCoord2f(s0, t0);
    glVertex2f(x0, y0);
    glTexCoord2f(s1, t0);
    glVertex2f(x1, y0);
    glTexCoord2f(s1, t1);
    glVertex2f(x1, y1);
    glTexCoord2f(s0, t1);
    glVertex2f(x0, y1);
    glEnd();
}

// n x n texels of one colour.
std::vector<RGBA> solid(int n, RGBA c) { return std::vector<RGBA>(size_t(n) * size_t(n), c); }

void tex_image_2d(int n, const std::vector<RGBA>& px, GLint level = 0) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
}

void nearest_filters() {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

// ------------------------------------------------------------------ a. share groups

// A W x H context of a share group (share: null for a new group).
struct SharedContext {
    static constexpr int W = 16, H = 16;
    OSMesaContext ctx = nullptr;
    std::vector<uint8_t> buffer = std::vector<uint8_t>(W * H * 4, 0);
    explicit SharedContext(OSMesaContext share) { ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, share); }
    ~SharedContext() { destroy(); }
    void destroy() {
        if (!ctx) return;
        if (OSMesaGetCurrentContext() == ctx) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
        OSMesaDestroyContext(ctx);
        ctx = nullptr;
    }
    bool make_current() {
        if (!ctx || !OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, W, H)) return false;
        window_ortho(W, H);
        return true;
    }
};

// A 2048 x 2048 RGBA texture (16 MB of texels) whose quadrants are red (lower
// left), green (lower right), blue (upper left) and yellow: a full-window quad
// with NEAREST shows each quadrant in its quarter of the window.
constexpr int kBig = 2048;
std::vector<RGBA> quadrant_image() {
    std::vector<RGBA> px(size_t(kBig) * kBig);
    for (int y = 0; y < kBig; ++y)
        for (int x = 0; x < kBig; ++x)
            px[size_t(y) * kBig + size_t(x)] = y < kBig / 2 ? (x < kBig / 2 ? kRed : kGreen) : (x < kBig / 2 ? kBlue : kYellow);
    return px;
}
// The four quarters of a W x H window drawn with the quadrant texture.
void expect_quadrants(int w, int h, const char* when) {
    EXPECT_EQ(read_pixel(w / 4, h / 4), kRed) << when;
    EXPECT_EQ(read_pixel(3 * w / 4, h / 4), kGreen) << when;
    EXPECT_EQ(read_pixel(w / 4, 3 * h / 4), kBlue) << when;
    EXPECT_EQ(read_pixel(3 * w / 4, 3 * h / 4), kYellow) << when;
}

// 3.8.12 across a share group: B draws with a texture, A deletes it, B draws
// again with the same texels; the name is free in the whole group at once
// (A may make a new texture of it, which B sees when it binds the name
// again); the old object and its 16 MB of texels are freed only once B no
// longer binds it and its queued draws are done.
TEST(TextureLifetime, DeleteInOneContextWhileBoundAndDrawnInAnother) {
    use_two_raster_threads();
    const size_t baseline = allocated_bytes();
    constexpr size_t kTexelBytes = size_t(kBig) * kBig * 4;
    {
        SharedContext a(nullptr);
        SharedContext b(a.ctx);
        ASSERT_NE(a.ctx, nullptr);
        ASSERT_NE(b.ctx, nullptr);
        const int W = SharedContext::W, H = SharedContext::H;

        ASSERT_TRUE(a.make_current());
        GLuint t = 0;
        glGenTextures(1, &t);
        glBindTexture(GL_TEXTURE_2D, t);
        nearest_filters();
        tex_image_2d(kBig, quadrant_image());
        ASSERT_STREQ(gl_error_name(glGetError()), "GL_NO_ERROR");
        glBindTexture(GL_TEXTURE_2D, 0);  // only B binds it from now on

        ASSERT_TRUE(b.make_current());
        glBindTexture(GL_TEXTURE_2D, t);
        glEnable(GL_TEXTURE_2D);
        glClear(GL_COLOR_BUFFER_BIT);
        quad(0, 0, float(W), float(H));
        glFinish();
        expect_quadrants(W, H, "B, before the delete");
        glClear(GL_COLOR_BUFFER_BIT);
        quad(0, 0, float(W), float(H));  // still queued (no glFinish) while A deletes

        ASSERT_TRUE(a.make_current());
        glDeleteTextures(1, &t);
        EXPECT_EQ(glIsTexture(t), GL_FALSE) << "3.8.12: a deleted name is unused at once";
        GLint bound = -1;
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
        EXPECT_EQ(bound, 0);
        EXPECT_GE(allocated_bytes(), baseline + kTexelBytes) << "B's binding still holds the texels";

        ASSERT_TRUE(b.make_current());
        glFinish();
        expect_quadrants(W, H, "B, the draw queued across A's delete");
        EXPECT_EQ(glIsTexture(t), GL_FALSE) << "the name is free in the whole share group";
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
        EXPECT_EQ(bound, GLint(t)) << "B's binding stays until B unbinds";
        // Still usable: changed and drawn with.
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glClear(GL_COLOR_BUFFER_BIT);
        quad(0, 0, float(W), float(H));
        glFinish();
        expect_quadrants(W, H, "B, after A's delete");
        EXPECT_STREQ(gl_error_name(glGetError()), "GL_NO_ERROR");

        // A reuses the freed name: a new object, not B's.
        ASSERT_TRUE(a.make_current());
        glBindTexture(GL_TEXTURE_2D, t);
        nearest_filters();
        tex_image_2d(1, solid(1, kWhite));
        glBindTexture(GL_TEXTURE_2D, 0);
        EXPECT_EQ(glIsTexture(t), GL_TRUE);

        ASSERT_TRUE(b.make_current());
        glClear(GL_COLOR_BUFFER_BIT);
        quad(0, 0, float(W), float(H));
        glFinish();
        expect_quadrants(W, H, "B, after A made a new texture of the name");
        // B binds the name again: now A's new texture; nothing holds the old
        // one once B has drawn with the new binding and finished.
        const long long held = (long long)allocated_bytes();
        glBindTexture(GL_TEXTURE_2D, t);
        glColor4f(0, 1, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_TRIANGLES);
        glTexCoord2f(0.5f, 0.5f);
        glVertex2f(-1, -1);
        glVertex2f(3 * W, -1);
        glVertex2f(-1, 3 * H);
        glEnd();
        glFinish();
        EXPECT_EQ(read_pixel(W / 2, H / 2), kGreen) << "white texel x green colour: A's new texture";
        EXPECT_GE(held - (long long)allocated_bytes(), (long long)(kTexelBytes - kTexelBytes / 8))
            << "the deleted texture's 16 MB of texels were freed";
        EXPECT_STREQ(gl_error_name(glGetError()), "GL_NO_ERROR");

        // The share group outlives A: B keeps drawing with the group's texture.
        a.destroy();
        ASSERT_TRUE(b.make_current());
        EXPECT_EQ(glIsTexture(t), GL_TRUE);
        glClear(GL_COLOR_BUFFER_BIT);
        quad(0, 0, float(W), float(H));
        glFinish();
        EXPECT_EQ(read_pixel(W / 2, H / 2), kWhite) << "A's white texel, glColor white";
        glDeleteTextures(1, &t);
        EXPECT_EQ(glIsTexture(t), GL_FALSE);
        EXPECT_STREQ(gl_error_name(glGetError()), "GL_NO_ERROR");
    }
    EXPECT_LT(allocated_bytes(), baseline + kTexelBytes / 4) << "everything freed with the contexts";
}

// The same with B drawing on its own thread while A, on the test's thread,
// deletes the texture B draws with and makes and deletes others in the
// group: B's pixels never change, nothing crashes, no sanitizer report.
TEST(TextureLifetime, DeleteWhileAnotherThreadDraws) {
    use_two_raster_threads();
    SharedContext a(nullptr);
    SharedContext b(a.ctx);
    ASSERT_NE(b.ctx, nullptr);
    const int W = SharedContext::W, H = SharedContext::H;
    ASSERT_TRUE(a.make_current());
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    nearest_filters();
    const std::vector<RGBA> img = [] {
        std::vector<RGBA> px(64 * 64);
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) px[size_t(y) * 64 + size_t(x)] = y < 32 ? (x < 32 ? kRed : kGreen) : (x < 32 ? kBlue : kYellow);
        return px;
    }();
    tex_image_2d(64, img);
    glBindTexture(GL_TEXTURE_2D, 0);
    glFinish();

    std::atomic<int> stage{0};  // 0: B binds, 1: B draws, 2: stop
    std::atomic<int> frames{0}, bad_frames{0};
    std::atomic<bool> b_ok{true};
    std::thread drawer([&] {
        if (!b.make_current()) {
            b_ok = false;
            stage = 1;
            return;
        }
        glBindTexture(GL_TEXTURE_2D, t);
        glEnable(GL_TEXTURE_2D);
        stage = 1;
        while (stage.load() != 2 || frames.load() < 8) {
            glClear(GL_COLOR_BUFFER_BIT);
            for (int i = 0; i < 50; ++i) quad(0, 0, float(W), float(H));
            glFinish();
            const bool ok = read_pixel(W / 4, H / 4) == kRed && read_pixel(3 * W / 4, H / 4) == kGreen &&
                            read_pixel(W / 4, 3 * H / 4) == kBlue && read_pixel(3 * W / 4, 3 * H / 4) == kYellow;
            if (!ok) ++bad_frames;
            ++frames;
            if (glGetError() != GL_NO_ERROR) b_ok = false;
        }
        OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    });
    while (stage.load() == 0) std::this_thread::yield();
    // A, while B draws: delete B's texture, then churn other names of the group.
    glDeleteTextures(1, &t);
    for (int i = 0; i < 40; ++i) {
        GLuint u = 0;
        glGenTextures(1, &u);
        glBindTexture(GL_TEXTURE_2D, u);
        tex_image_2d(8, solid(8, kWhite));
        glBindTexture(GL_TEXTURE_2D, 0);
        glDeleteTextures(1, &u);
    }
    EXPECT_EQ(glIsTexture(t), GL_FALSE);
    stage = 2;
    drawer.join();
    EXPECT_TRUE(b_ok.load()) << "B could not be made current, or B had a GL error";
    EXPECT_GE(frames.load(), 8);
    EXPECT_EQ(bad_frames.load(), 0) << "frames of B that did not show the deleted texture's texels";
    EXPECT_STREQ(gl_error_name(glGetError()), "GL_NO_ERROR");
}

// ------------------------------------------------------------------ b. changes while a frame is rasterized

// A 32 x 16 window, two raster threads. `heavy_draw` fills the left half
// with more primitives than one scene holds (8192: raster/rasterizer.cpp), so
// the first scene is already in the pool's hands when the change comes; the
// right half is drawn after the change, and glFinish ends the frame.
class QueuedChange : public ::testing::Test {
protected:
    static constexpr int W = 32, H = 16;
    void SetUp() override {
        use_two_raster_threads();
        os_ = std::make_unique<Offscreen>(W, H);
        ASSERT_TRUE(os_->ok());
        drain_gl_errors();
        window_ortho(W, H);
        const char* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
        ASSERT_NE(r, nullptr);
        EXPECT_NE(std::strstr(r, "(2 threads)"), nullptr) << r;
        glGenTextures(1, &tex_);
        glBindTexture(GL_TEXTURE_2D, tex_);
        nearest_filters();
        glEnable(GL_TEXTURE_2D);
    }
    void TearDown() override {
        EXPECT_STREQ(gl_error_name(glGetError()), "GL_NO_ERROR") << "a GL error was left unread";
        glDeleteTextures(1, &tex_);
        os_.reset();
    }
    // The left half, 5000 times (10000 triangles), texture coordinates (s0, t0) - (s1, t1).
    void heavy_draw(float s0 = 0, float t0 = 0, float s1 = 1, float t1 = 1) {
        for (int i = 0; i < 5000; ++i) quad(0, 0, W / 2.0f, float(H), s0, t0, s1, t1);
    }
    void right_draw(float s0 = 0, float t0 = 0, float s1 = 1, float t1 = 1) {
        quad(W / 2.0f, 0, float(W), float(H), s0, t0, s1, t1);
    }
    // Runs `frame` (heavy draw, change, right draw) a few times; each time
    // the left half must be `left` and the right half `right` everywhere.
    void expect_frames(const std::function<void()>& setup, const std::function<void()>& frame, RGBA left, RGBA right,
                       int rounds = 3) {
        for (int round = 0; round < rounds; ++round) {
            setup();
            glClearColor(0, 0, 0, 0);
            glClear(GL_COLOR_BUFFER_BIT);
            frame();
            glFinish();
            const std::vector<RGBA> img = read_color(W, H);
            int wrong_left = 0, wrong_right = 0;
            for (int y = 0; y < H; ++y)
                for (int x = 0; x < W; ++x) {
                    const RGBA c = img[size_t(y) * W + size_t(x)];
                    if (x < W / 2 && c != left) ++wrong_left;
                    if (x >= W / 2 && c != right) ++wrong_right;
                }
            EXPECT_EQ(wrong_left, 0) << "round " << round << ": left half (drawn before the change) should be " << left
                                     << ", e.g. (4,8) is " << img[8 * W + 4];
            EXPECT_EQ(wrong_right, 0) << "round " << round << ": right half (drawn after the change) should be "
                                      << right << ", e.g. (28,8) is " << img[8 * W + 28];
        }
    }
    std::unique_ptr<Offscreen> os_;
    GLuint tex_ = 0;
};

TEST_F(QueuedChange, TexImage2DWithOtherDataAndSize) {
    expect_frames([] { tex_image_2d(1, solid(1, kRed)); },
                  [&] {
                      heavy_draw();
                      tex_image_2d(2, solid(2, kBlue));  // a new image of another size
                      right_draw();
                  },
                  kRed, kBlue);
}

TEST_F(QueuedChange, TexSubImage2D) {
    expect_frames([] { tex_image_2d(4, solid(4, kRed)); },
                  [&] {
                      heavy_draw();
                      const std::vector<RGBA> g = solid(4, kGreen);
                      glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, g.data());
                      right_draw();
                  },
                  kRed, kGreen);
}

TEST_F(QueuedChange, TexSubImage2DOfALevelNoDrawUses) {
    // Level 1 is not used by the NEAREST (non-mipmap) sampler: changed in
    // place while the draws queued with level 0 run; then a mipmap filter uses it.
    expect_frames(
        [] {
            tex_image_2d(2, solid(2, kRed), 0);
            tex_image_2d(1, solid(1, kRed), 1);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        },
        [&] {
            heavy_draw();
            const std::vector<RGBA> y = solid(1, kYellow);
            glTexSubImage2D(GL_TEXTURE_2D, 1, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, y.data());
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
            right_draw(0, 0, 32, 32);  // 16 x 16 pixels over 64 x 64 texels: minified 4x, level 1
        },
        kRed, kYellow);
}

TEST_F(QueuedChange, CopyTexSubImage2D) {
    // The copy reads what the queued draws wrote (3.8.2: the framebuffer as
    // drawn so far): a green square drawn untextured just before it.
    expect_frames([] { tex_image_2d(2, solid(2, kRed)); },
                  [&] {
                      heavy_draw();
                      glDisable(GL_TEXTURE_2D);
                      glColor4f(0, 1, 0, 1);
                      glRectf(W / 2.0f, 0, W / 2.0f + 2, 2);  // queued; overdrawn by the right half below
                      glEnable(GL_TEXTURE_2D);
                      glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, W / 2, 0, 2, 2);
                      right_draw();
                  },
                  kRed, kGreen);
}

TEST_F(QueuedChange, TexParameterWrapAndBorderColour) {
    // s = 1.25 on a 2 x 1 texture (red | blue): REPEAT reads texel 0, CLAMP_TO_EDGE texel 1.
    const std::vector<RGBA> rb = {kRed, kBlue};
    auto image = [&] {
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, rb.data());
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    };
    expect_frames(image,
                  [&] {
                      heavy_draw(1.25f, 0.5f, 1.25f, 0.5f);
                      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
                      right_draw(1.25f, 0.5f, 1.25f, 0.5f);
                  },
                  kRed, kBlue);
    // CLAMP_TO_BORDER with one border colour, then another (3.8.7).
    const float yellow[4] = {1, 1, 0, 1}, white[4] = {1, 1, 1, 1};
    expect_frames(
        [&] {
            image();
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
            glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, yellow);
        },
        [&] {
            heavy_draw(1.25f, 0.5f, 1.25f, 0.5f);
            glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, white);
            right_draw(1.25f, 0.5f, 1.25f, 0.5f);
        },
        kYellow, kWhite);
}

TEST_F(QueuedChange, DeleteTheBoundTexture) {
    // 3.8.12: deleting the bound texture binds texture 0, whose 2D default
    // has no image: incomplete, the unit is off, the fragment keeps glColor.
    expect_frames(
        [&] {
            if (!glIsTexture(tex_)) {
                glGenTextures(1, &tex_);
                glBindTexture(GL_TEXTURE_2D, tex_);
                nearest_filters();
            }
            tex_image_2d(2, solid(2, kRed));
        },
        [&] {
            heavy_draw();
            glDeleteTextures(1, &tex_);
            GLint bound = -1;
            glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
            EXPECT_EQ(bound, 0);
            right_draw();
        },
        kRed, kWhite);
    // The same name bound again is a new, empty texture (incomplete: glColor).
    expect_frames(
        [&] {
            glBindTexture(GL_TEXTURE_2D, tex_);
            nearest_filters();
            tex_image_2d(2, solid(2, kGreen));
        },
        [&] {
            heavy_draw();
            glDeleteTextures(1, &tex_);
            glBindTexture(GL_TEXTURE_2D, tex_);
            right_draw();
        },
        kGreen, kWhite);
}

TEST_F(QueuedChange, GenerateMipmap) {
    // GL_GENERATE_MIPMAP (1.4, 3.8.8): the base level changed while draws
    // that sample level 2 are queued; its regenerated levels must not reach them.
    auto setup = [] {
        glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
        tex_image_2d(4, solid(4, kRed));
    };
    // 16 x 16 pixels over 64 x 64 texels (coordinates 0..16 repeated): lambda = 2, level 2 (1 x 1).
    expect_frames(setup,
                  [&] {
                      heavy_draw(0, 0, 16, 16);
                      const std::vector<RGBA> g = solid(4, kGreen);
                      glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, g.data());
                      right_draw(0, 0, 16, 16);
                  },
                  kRed, kGreen);
    expect_frames(setup,
                  [&] {
                      heavy_draw(0, 0, 16, 16);
                      tex_image_2d(4, solid(4, kBlue));
                      right_draw(0, 0, 16, 16);
                  },
                  kRed, kBlue);
    // Generation turned off, then a new base level: the old levels 1 and 2 stay
    // and the queued draws still see the red ones.
    expect_frames(setup,
                  [&] {
                      heavy_draw(0, 0, 16, 16);
                      glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_FALSE);
                      tex_image_2d(4, solid(4, kBlue));
                      const std::vector<RGBA> y = solid(1, kYellow);
                      glTexSubImage2D(GL_TEXTURE_2D, 2, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, y.data());
                      right_draw(0, 0, 16, 16);
                  },
                  kRed, kYellow);
}

TEST_F(QueuedChange, ManyChangesInOneFrame) {
    // Every quad of a frame sees its own version: 64 columns-strips of the
    // left half, each after a glTexSubImage2D with its own colour, then the
    // whole frame rasterized at once.
    tex_image_2d(1, solid(1, kBlack));
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    for (int i = 0; i < 3000; ++i) quad(0, 0, float(W), float(H));  // fills the first scene
    for (int x = 0; x < W; ++x) {
        const RGBA c{uint8_t(8 * x), uint8_t(255 - 8 * x), uint8_t(x * 37), 255};
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &c);
        for (int i = 0; i < 100; ++i) quad(float(x), 0, float(x + 1), float(H));
    }
    glFinish();
    const std::vector<RGBA> img = read_color(W, H);
    for (int x = 0; x < W; ++x) {
        const RGBA c{uint8_t(8 * x), uint8_t(255 - 8 * x), uint8_t(x * 37), 255};
        EXPECT_EQ(img[size_t(H / 2) * W + size_t(x)], c) << "column " << x;
    }
}

// ------------------------------------------------------------------ c. larger than memory allows

#if !defined(__SANITIZE_ADDRESS__)
// What a child process reports through its pipe.
struct OomReport {
    int ran = 0;             // 1: the scenario ran to its end
    GLenum error[8] = {};    // glGetError after each step
    GLint width[8] = {};     // level 0's GL_TEXTURE_WIDTH after each step
    RGBA texel[8] = {};      // texel (0, 0) of level 0 read back (glGetTexImage; small images) after each step
    RGBA drawn[8] = {};      // the middle texel as a draw shows it after each step
    GLint proxy_width = 0;   // GL_PROXY_TEXTURE_3D's width for 512^3 + border
};

long vm_size_kb() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("VmSize:", 0) == 0) return std::stol(line.substr(7));
    return 0;
}

// Limits the address space to what is mapped now plus `mb` megabytes (the
// soft limit: it can be raised again up to the hard one).
bool limit_headroom(int mb) {
    const long kb = vm_size_kb();
    rlimit lim{};
    if (kb <= 0 || getrlimit(RLIMIT_AS, &lim) != 0) return false;
    const rlim_t want = rlim_t(kb) * 1024 + (rlim_t(mb) << 20);
    if (lim.rlim_max != RLIM_INFINITY && want > lim.rlim_max) return false;
    lim.rlim_cur = want;
    return setrlimit(RLIMIT_AS, &lim) == 0;
}
void unlimit() {
    rlimit lim{};
    getrlimit(RLIMIT_AS, &lim);
    lim.rlim_cur = lim.rlim_max;
    setrlimit(RLIMIT_AS, &lim);
}

// (ctest runs this case in a process of its own, unit.texture_out_of_memory:
// free heap blocks left by earlier tests would be inherited by the child and
// serve allocations inside the limit.)
// Runs `scenario` in a forked child (its own context: the parent's raster
// threads do not exist there; one malloc arena, so that a raster thread's
// first allocation maps no new 64 MB arena under the limit; large blocks
// always mapped and unmapped) and returns its
// report through a pipe. The scenario sets its limits step by step.
bool run_in_child(void (*scenario)(OomReport&), OomReport& out, std::string& why) {
    int fds[2];
    if (pipe(fds) != 0) {
        why = "pipe failed";
        return false;
    }
    const pid_t pid = fork();
    if (pid < 0) {
        why = "fork failed";
        return false;
    }
    if (pid == 0) {
        close(fds[0]);
        OomReport r;
        mallopt(M_ARENA_MAX, 1);
        // Every block from 256 KB up is its own mapping, unmapped when freed
        // (a fixed threshold; glibc's dynamic one would serve later blocks
        // from freed heap inside the limit), so each limit below means what it says.
        mallopt(M_MMAP_THRESHOLD, 256 * 1024);
        mallopt(M_TRIM_THRESHOLD, 256 * 1024);
        {
            Offscreen os(16, 16);
            if (os.ok()) {
                window_ortho(16, 16);
                // Warm up: the raster threads and their stacks exist before any limit.
                glClear(GL_COLOR_BUFFER_BIT);
                quad(0, 0, 16, 16);
                glFinish();
                scenario(r);
                unlimit();
            }
        }
        const ssize_t n = write(fds[1], &r, sizeof r);
        close(fds[1]);
        _exit(n == ssize_t(sizeof r) ? 0 : 1);
    }
    close(fds[1]);
    ssize_t got = 0;
    while (got < ssize_t(sizeof out)) {
        const ssize_t n = read(fds[0], reinterpret_cast<char*>(&out) + got, sizeof out - size_t(got));
        if (n <= 0) break;
        got += n;
    }
    close(fds[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        why = WIFSIGNALED(status) ? "the child died of signal " + std::to_string(WTERMSIG(status))
                                  : "the child exited with " + std::to_string(WEXITSTATUS(status));
        return false;
    }
    if (got != ssize_t(sizeof out) || !out.ran) {
        why = "the child did not run the scenario to its end (context, or an address-space limit, failed)";
        return false;
    }
    return true;
}

RGBA texel00(GLenum target) {
    GLint w = 0, h = 0, d = 0;
    glGetTexLevelParameteriv(target, 0, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(target, 0, GL_TEXTURE_HEIGHT, &h);
    glGetTexLevelParameteriv(target, 0, GL_TEXTURE_DEPTH, &d);
    if (w <= 0 || w > 64 || h > 64 || d > 64) return RGBA{1, 2, 3, 4};  // only small images are read back
    std::vector<RGBA> px(size_t(w) * size_t(h) * size_t(d));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(target, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    return px[0];
}

// A full-window draw of the bound texture of `target` at coordinates (0.5, 0.5, 0.5).
RGBA draw_with(GLenum target) {
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(target);
    glColor4f(1, 1, 1, 1);
    glBegin(GL_TRIANGLES);
    glTexCoord3f(0.5f, 0.5f, 0.5f);
    glVertex2f(-1, -1);
    glVertex2f(48, -1);
    glVertex2f(-1, 48);
    glEnd();
    glDisable(target);
    glFinish();
    return read_pixel(8, 8);
}

// After step `step`: its error (read under the limit), then, with the
// limit lifted, the level's width, texel and a draw.
void record(OomReport& r, int step, GLenum target) {
    r.error[step] = glGetError();
    unlimit();
    glGetTexLevelParameteriv(target, 0, GL_TEXTURE_WIDTH, &r.width[step]);
    r.texel[step] = texel00(target);
    r.drawn[step] = draw_with(target);
    drain_gl_errors();
}

// The images at the largest sizes the proxies accept, each step under an
// address-space limit just above or below what it needs:
//  0. 3D 514^3 (512^3 + border, 543 MB) with 256 MB to spare: too large;
//  2. 2D 4096^2 with client data, 200 MB to spare: its 64 MB of texels fit,
//     the 256 MB of unpacked pixels beside them do not;
//  3. 2D 4096^2 without data, 256 MB to spare: fits;
//  4. a sub-image of half of it while a queued draw holds the level, 150 MB
//     to spare: the copy (64 MB) fits, the 128 MB of unpacked pixels do not;
//  5. GL_GENERATE_MIPMAP with a new 4096^2 base level, 74 MB to spare: the
//     level (64 MB) fits, its 21 MB of mipmaps do not;
//  6. later work, a small image: fine.
void oom_scenario(OomReport& r) {
    GLuint t3 = 0, t2 = 0;
    glGenTextures(1, &t3);
    glBindTexture(GL_TEXTURE_3D, t3);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    const std::vector<RGBA> g8(8, kGreen);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, g8.data());
    glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGBA, 514, 514, 514, 1, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_3D, 0, GL_TEXTURE_WIDTH, &r.proxy_width);
    if (!limit_headroom(256)) return;
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 514, 514, 514, 1, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    record(r, 0, GL_TEXTURE_3D);
    glBindTexture(GL_TEXTURE_3D, 0);
    glDeleteTextures(1, &t3);

    glGenTextures(1, &t2);
    glBindTexture(GL_TEXTURE_2D, t2);
    nearest_filters();
    tex_image_2d(4, solid(4, kBlue));
    record(r, 1, GL_TEXTURE_2D);
    {
        const std::vector<RGBA> big(size_t(4096) * 4096, kRed);
        if (!limit_headroom(200)) return;
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4096, 4096, 0, GL_RGBA, GL_UNSIGNED_BYTE, big.data());
        record(r, 2, GL_TEXTURE_2D);
    }
    if (!limit_headroom(256)) return;
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4096, 4096, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    record(r, 3, GL_TEXTURE_2D);
    {
        const std::vector<RGBA> big(size_t(2048) * 4096, kYellow);
        glEnable(GL_TEXTURE_2D);
        quad(0, 0, 16, 16);  // queued: holds the level
        if (!limit_headroom(150)) return;
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4096, 2048, GL_RGBA, GL_UNSIGNED_BYTE, big.data());
        glDisable(GL_TEXTURE_2D);
        record(r, 4, GL_TEXTURE_2D);
    }
    // The middle texel white, so that the old level can be told from a new one.
    const RGBA w = kWhite;
    glTexSubImage2D(GL_TEXTURE_2D, 0, 2048, 2048, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &w);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glFinish();
    if (!limit_headroom(74)) return;
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4096, 4096, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    record(r, 5, GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_FALSE);
    tex_image_2d(2, solid(2, kGreen));
    record(r, 6, GL_TEXTURE_2D);
    glDeleteTextures(1, &t2);
    r.ran = 1;
}

#endif  // !__SANITIZE_ADDRESS__

TEST(TextureLifetime, ImagesLargerThanMemoryAllows) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "under AddressSanitizer an address-space limit cannot be used (its shadow memory reserves "
                    "terabytes) and its operator new aborts instead of throwing std::bad_alloc, so "
                    "GL_OUT_OF_MEMORY cannot be provoked; this case runs in the normal build (ctest -L unit)";
#else
    OomReport r;
    std::string why;
    ASSERT_TRUE(run_in_child(&oom_scenario, r, why)) << why;
    EXPECT_EQ(r.proxy_width, 514) << "GL_PROXY_TEXTURE_3D accepts 512^3 with a border";
    // 0. 3D: out of memory; the old 2 x 2 x 2 green image kept and drawn.
    EXPECT_STREQ(gl_error_name(r.error[0]), "GL_OUT_OF_MEMORY");
    EXPECT_EQ(r.width[0], 2);
    EXPECT_EQ(r.texel[0], kGreen);
    EXPECT_EQ(r.drawn[0], kGreen);
    EXPECT_STREQ(gl_error_name(r.error[1]), "GL_NO_ERROR");
    EXPECT_EQ(r.drawn[1], kBlue);
    // 2. 2D with client data: out of memory; 4 x 4 blue kept.
    EXPECT_STREQ(gl_error_name(r.error[2]), "GL_OUT_OF_MEMORY");
    EXPECT_EQ(r.width[2], 4);
    EXPECT_EQ(r.texel[2], kBlue);
    EXPECT_EQ(r.drawn[2], kBlue);
    // 3. The largest 2D image without data fits: texels 0 (transparent black).
    EXPECT_STREQ(gl_error_name(r.error[3]), "GL_NO_ERROR");
    EXPECT_EQ(r.width[3], 4096);
    EXPECT_EQ(r.drawn[3], kBlack);
    // 4. The sub-image that has to copy: out of memory; the level unchanged.
    EXPECT_STREQ(gl_error_name(r.error[4]), "GL_OUT_OF_MEMORY");
    EXPECT_EQ(r.width[4], 4096);
    EXPECT_EQ(r.drawn[4], kBlack);
    // 5. Mipmap generation out of memory: the whole command undone, the old
    //    base level (white middle texel) kept.
    EXPECT_STREQ(gl_error_name(r.error[5]), "GL_OUT_OF_MEMORY");
    EXPECT_EQ(r.width[5], 4096);
    EXPECT_EQ(r.drawn[5], kWhite);
    // 6. Afterwards everything works.
    EXPECT_STREQ(gl_error_name(r.error[6]), "GL_NO_ERROR");
    EXPECT_EQ(r.width[6], 2);
    EXPECT_EQ(r.texel[6], kGreen);
    EXPECT_EQ(r.drawn[6], kGreen);
#endif
}

// The largest images the proxies accept really work (no size overflow in
// the storage or the sampler's addressing): 2D 4096^2 + border and 3D
// 512^3 ... here 256^3 + border, to keep the test's memory small, with a
// texel set at the far corner and read back by a draw. Runs under the
// sanitizers too.
TEST(TextureLifetime, LargestImagesWork) {
    Offscreen os(16, 16);
    ASSERT_TRUE(os.ok());
    window_ortho(16, 16);
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    nearest_filters();
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 4098, 4098, 1, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    GLint pw = 0;
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &pw);
    EXPECT_EQ(pw, 4098);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4098, 4098, 1, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    EXPECT_STREQ(gl_error_name(glGetError()), "GL_NO_ERROR");
    const RGBA c = kYellow;
    glTexSubImage2D(GL_TEXTURE_2D, 0, 4095, 4095, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &c);
    glEnable(GL_TEXTURE_2D);
    // The last inner texel (4095, 4095) is at s = t = (4095.5) / 4096.
    const float st = 4095.5f / 4096.0f;
    glClear(GL_COLOR_BUFFER_BIT);
    quad(0, 0, 16, 16, st, st, st, st);
    glFinish();
    EXPECT_EQ(read_pixel(8, 8), kYellow);
    glDisable(GL_TEXTURE_2D);
    glDeleteTextures(1, &t);

    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_3D, t);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGBA, 514, 514, 514, 1, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_3D, 0, GL_TEXTURE_WIDTH, &pw);
    EXPECT_EQ(pw, 514);
    glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGBA, 1026, 2, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_3D, 0, GL_TEXTURE_WIDTH, &pw);
    EXPECT_EQ(pw, 0) << "1024 > GL_MAX_3D_TEXTURE_SIZE";
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 258, 258, 258, 1, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    EXPECT_STREQ(gl_error_name(glGetError()), "GL_NO_ERROR");
    glTexSubImage3D(GL_TEXTURE_3D, 0, 255, 255, 255, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &c);
    glEnable(GL_TEXTURE_3D);
    const float str = 255.5f / 256.0f;
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4f(1, 1, 1, 1);
    glBegin(GL_QUADS);
    glTexCoord3f(str, str, str);
    glVertex2f(0, 0);
    glVertex2f(16, 0);
    glVertex2f(16, 16);
    glVertex2f(0, 16);
    glEnd();
    glFinish();
    EXPECT_EQ(read_pixel(8, 8), kYellow);
    glDisable(GL_TEXTURE_3D);
    glDeleteTextures(1, &t);
    EXPECT_STREQ(gl_error_name(glGetError()), "GL_NO_ERROR");
}

}  // namespace
}  // namespace glshim_test
