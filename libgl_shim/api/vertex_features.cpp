// GL 1.4 (GL 1.5 spec 3.3): glPointParameter{f,i}[v] -- the point size clamp
// GL_POINT_SIZE_MIN / GL_POINT_SIZE_MAX, GL_POINT_FADE_THRESHOLD_SIZE and the
// distance attenuation coefficients (a, b, c) of the derived point size,
// computed per vertex by tnl/pipeline.cpp -- and the glGet values of the
// vertex-side GL 1.4 state (api/vertex_features.h).
#include "api/vertex_features.h"

#include "api/api_util.h"

namespace glshim {

namespace {

// One value per pname except the three attenuation coefficients.
void point_parameter(Context* ctx, GLenum pname, const float* v) {
    RasterizationState& r = ctx->rast;
    switch (pname) {
        case GL_POINT_SIZE_MIN:
        case GL_POINT_SIZE_MAX:
        case GL_POINT_FADE_THRESHOLD_SIZE:
            if (v[0] < 0.0f) {  // the reference page: negative sizes are INVALID_VALUE
                ctx->set_error(GL_INVALID_VALUE);
                return;
            }
            (pname == GL_POINT_SIZE_MIN ? r.point_size_min
                                        : pname == GL_POINT_SIZE_MAX ? r.point_size_max : r.point_fade_threshold) = v[0];
            break;
        case GL_POINT_DISTANCE_ATTENUATION:
            for (int i = 0; i < 3; ++i) r.point_distance_attenuation[i] = v[i];
            break;
        default: ctx->set_error(GL_INVALID_ENUM); return;
    }
    ctx->dirty |= kDirtyPoint;
}

}  // namespace

bool query_vertex_feature(const Context& c, GLenum pname, VertexFeatureValues& out) {
    auto one = [&](double x, bool is_float) {
        out.v[0] = x;
        out.n = 1;
        out.is_float = is_float;
        return true;
    };
    switch (pname) {
        case GL_POINT_SIZE_MIN: return one(c.rast.point_size_min, true);
        case GL_POINT_SIZE_MAX: return one(c.rast.point_size_max, true);
        case GL_POINT_FADE_THRESHOLD_SIZE: return one(c.rast.point_fade_threshold, true);
        case GL_POINT_DISTANCE_ATTENUATION:
            for (int i = 0; i < 3; ++i) out.v[i] = c.rast.point_distance_attenuation[i];
            out.n = 3;
            out.is_float = true;
            return true;
        case GL_CURRENT_SECONDARY_COLOR:
            for (int i = 0; i < 4; ++i) out.v[i] = c.current.secondary_color[i];
            out.n = 4;
            out.is_float = true;
            out.is_color = true;
            return true;
        case GL_CURRENT_FOG_COORDINATE: return one(c.current.fog_coord, true);
        case GL_SECONDARY_COLOR_ARRAY_SIZE: return one(c.arrays.secondary_color.size, false);
        case GL_SECONDARY_COLOR_ARRAY_TYPE: return one(c.arrays.secondary_color.type, false);
        case GL_SECONDARY_COLOR_ARRAY_STRIDE: return one(c.arrays.secondary_color.stride, false);
        case GL_FOG_COORDINATE_ARRAY_TYPE: return one(c.arrays.fog_coord.type, false);
        case GL_FOG_COORDINATE_ARRAY_STRIDE: return one(c.arrays.fog_coord.stride, false);
        default: return false;
    }
}

namespace gl {

void GLAPIENTRY glPointParameterf(GLenum pname, GLfloat param) {
    GLSHIM_OUTSIDE_BEGIN_END()
    if (pname == GL_POINT_DISTANCE_ATTENUATION) {  // three values: only the vector forms
        ctx->set_error(GL_INVALID_ENUM);
        return;
    }
    point_parameter(ctx, pname, &param);
}

void GLAPIENTRY glPointParameterfv(GLenum pname, const GLfloat* params) {
    GLSHIM_OUTSIDE_BEGIN_END()
    if (!params) return;
    point_parameter(ctx, pname, params);
}

void GLAPIENTRY glPointParameteri(GLenum pname, GLint param) {
    GLSHIM_OUTSIDE_BEGIN_END()
    if (pname == GL_POINT_DISTANCE_ATTENUATION) {
        ctx->set_error(GL_INVALID_ENUM);
        return;
    }
    const float v = float(param);
    point_parameter(ctx, pname, &v);
}

void GLAPIENTRY glPointParameteriv(GLenum pname, const GLint* params) {
    GLSHIM_OUTSIDE_BEGIN_END()
    if (!params) return;
    float v[3] = {float(params[0]), 0.0f, 0.0f};
    if (pname == GL_POINT_DISTANCE_ATTENUATION) {
        v[1] = float(params[1]);
        v[2] = float(params[2]);
    }
    point_parameter(ctx, pname, v);
}

}  // namespace gl
}  // namespace glshim
