// The geometry pipeline, stage by stage (GL 1.5 spec 2.10 - 2.14, 3.5):
//   vertex stage (tnl/vertex_stage.cpp): object -> eye (modelview) -> clip (projection), lighting
//   assembly (tnl/assembly.cpp): primitives by type, provoking vertex, face, culling, polygon mode
//   clipping (clip/clip.cpp): view volume and user planes in homogeneous coordinates
//   divide + viewport (tnl/assembly.cpp), then raster/ (triangles, lines, points)
#pragma once
#include <GL/gl.h>

#include <cmath>

#include "state/context.h"

namespace glshim::tnl {

// A vertex after the vertex stage.
struct TnlVertex {
    glm::vec4 clip;       // clip coordinates
    glm::vec4 eye;        // eye coordinates (valid when the draw needs them)
    glm::vec3 normal;     // eye-space normal (valid when lighting or Phong shading)
    glm::vec4 color[2];   // [0] front colour, [1] back colour (two-sided lighting); clamped to [0,1]
    glm::vec4 secondary[2];  // GL_SEPARATE_SPECULAR_COLOR: specular sum per face (valid when LightingChoice::secondary)
    glm::vec4 texcoord;
    bool edge_flag;
};

// A vertex as glVertex captures it: the position and the current attributes.
inline ImmVertex capture_vertex(const Context& ctx, float x, float y, float z, float w) {
    return ImmVertex{glm::vec4(x, y, z, w), ctx.current.color, ctx.current.secondary_color,
                     ctx.current.fog_coord, ctx.current.normal, ctx.current.texcoord, ctx.current.edge_flag};
}

// 2.11.3: the eye-space normal (inverse transpose of the modelview's upper
// 3x3, then GL_RESCALE_NORMAL or GL_NORMALIZE). A zero normal stays zero.
inline glm::vec3 eye_normal(const Context& ctx, const glm::vec3& n) {
    glm::vec3 nv = ctx.derived.normal_matrix * n;
    if (ctx.normalize) {
        float len = glm::length(nv);
        return len > 0.0f && std::isfinite(len) ? nv / len : glm::vec3(0.0f);
    }
    if (ctx.rescale_normal) nv *= ctx.derived.rescale_factor;
    return nv;
}

// Draws n vertices captured between glBegin(mode) and glEnd (or from arrays).
void draw(Context& ctx, GLenum mode, const ImmVertex* v, int n);

// 2.14.3: with GL_COLOR_MATERIAL enabled, the current colour tracks into the
// material parameters selected by glColorMaterial.
void apply_color_material(Context& ctx);

}  // namespace glshim::tnl
