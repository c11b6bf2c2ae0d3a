// Validation: folds the dirty state groups into what the pipeline runs with —
// the combined matrices, the lighting routine for the lighting state, and the
// immutable fragment state block handed to the raster stage.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "state/context.h"
#include "state/stats.h"
#include "tnl/lighting.h"
#include "tnl/phong.h"

namespace glshim {

namespace {

raster::DepthFunc depth_func(GLenum f) {
    return static_cast<raster::DepthFunc>(std::clamp<int>(int(f) - int(GL_NEVER), 0, 7));
}

// GLSHIM_PRECISION=fast|standard|exact (read once).
int precision_setting() {
    static const int p = [] {
        const char* s = std::getenv("GLSHIM_PRECISION");
        if (!s) return 1;
        std::string v(s);
        if (v == "fast") return 0;
        if (v == "exact") return 2;
        return 1;
    }();
    return p;
}

}  // namespace

void Context::validate() {
    Derived& d = derived;
    stats->validations++;
    if (dirty & (kDirtyTransform | kDirtyLighting)) {
        d.modelview_d = modelview.top();
        d.projection_d = projection.top();
        d.modelview = glm::mat4(d.modelview_d);
        d.projection = glm::mat4(d.projection_d);
        d.mvp = glm::mat4(d.projection_d * d.modelview_d);
        // 2.11.3: normals by the inverse transpose of the upper 3x3. A singular
        // modelview has no inverse: its normals become zero (lit by ambient and
        // emission only) instead of NaN.
        glm::dmat3 m3(d.modelview_d);
        double det = glm::determinant(m3);
        if (det != 0.0 && std::isfinite(det)) {
            glm::dmat3 inv_t = glm::transpose(glm::inverse(m3));
            d.normal_matrix = glm::mat3(inv_t);
            // 2.11.3: rescale factor 1 / sqrt(m31^2 + m32^2 + m33^2) of the inverse (third row).
            glm::dmat3 inv = glm::inverse(m3);
            double s = std::sqrt(inv[0][2] * inv[0][2] + inv[1][2] * inv[1][2] + inv[2][2] * inv[2][2]);
            d.rescale_factor = s > 0.0 ? float(1.0 / s) : 1.0f;
        } else {
            d.normal_matrix = glm::mat3(0.0f);
            d.rescale_factor = 1.0f;
        }
        const ViewportState& v = viewport;
        d.vp_sx = v.width * 0.5;
        d.vp_sy = v.height * 0.5;
        d.vp_ox = v.x + d.vp_sx;
        d.vp_oy = v.y + d.vp_sy;
        d.vp_sz = (v.far_val - v.near_val) * 0.5;
        d.vp_oz = (v.far_val + v.near_val) * 0.5;
    }
    if (dirty & kDirtyClip) {
        d.enabled_clip_planes = 0;
        for (int i = 0; i < kMaxClipPlanes; ++i) {
            if (clip_plane_enabled[i]) d.enabled_clip_planes |= 1 << i;
            d.clip_planes_eye[i] = glm::vec4(clip_plane[i]);
        }
    }
    if (dirty & (kDirtyLighting | kDirtyRaster | kDirtyTransform)) {
        d.lighting = tnl::choose_lighting(*this);
        // GL_PHONG_WIN evaluates the lighting equation per fragment; with
        // lighting off there is nothing to evaluate and it shades smoothly.
        d.phong = lighting.shade_model == GL_PHONG_WIN && lighting.enabled;
        d.num_varyings = d.phong ? 10 : (d.lighting.secondary ? 8 : 4);
        d.needs_eye = d.lighting.needs_eye || d.phong;
        d.needs_normal = d.lighting.needs_normal || d.phong;
    }
    if (dirty & (kDirtyRaster | kDirtyLighting | kDirtyTransform)) {
        raster::DrawState s;
        // 4.1.5: with no depth buffer the depth test always passes (and writes nothing).
        s.depth_test = frag.depth_test && has_depth_buffer;
        s.depth_func = depth_func(frag.depth_func);
        s.depth_write = frag.depth_mask;
        s.scissor_test = frag.scissor_test;
        s.scissor_x = frag.scissor_x;
        s.scissor_y = frag.scissor_y;
        s.scissor_w = frag.scissor_w;
        s.scissor_h = frag.scissor_h;
        s.color_mask = uint8_t((frag.color_mask[0] ? 1 : 0) | (frag.color_mask[1] ? 2 : 0) |
                               (frag.color_mask[2] ? 4 : 0) | (frag.color_mask[3] ? 8 : 0));
        s.flat = lighting.shade_model == GL_FLAT;
        s.layout = varying_layout(d.lighting.secondary, false, d.phong);
        s.num_varyings = s.layout.count;
        // 3.5.x / GL_PERSPECTIVE_CORRECTION_HINT: GL_FASTEST (or GLSHIM_PRECISION=fast)
        // interpolates varyings linearly in screen space.
        s.perspective = !(hints.perspective_correction == GL_FASTEST || precision_setting() == 0);
        s.point_size = std::clamp(rast.point_size, 1.0f, kMaxPointSize);
        s.line_width = std::clamp(rast.line_width, 1.0f, kMaxLineWidth);
        if (d.phong) {
            raster::DrawState back = s;
            tnl::setup_phong(*this, s, back);
            d.draw_state[0] = std::make_shared<const raster::DrawState>(s);
            d.draw_state[1] = d.lighting.two_sided ? std::make_shared<const raster::DrawState>(back) : d.draw_state[0];
        } else {
            if (d.lighting.secondary) tnl::setup_color_sum(s);  // 3.9: primary + secondary per fragment
            d.draw_state[0] = std::make_shared<const raster::DrawState>(s);
            d.draw_state[1] = d.draw_state[0];
        }
        rasterizer.set_state(d.draw_state[0]);
    }
    dirty = 0;
}

}  // namespace glshim
