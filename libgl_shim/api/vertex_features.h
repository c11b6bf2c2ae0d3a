// GL 1.4 vertex-side state of the fragment features (api/vertex_features.cpp):
// the answers of glGet for the point parameters (3.3), the current secondary
// colour and fog coordinate (2.7) and the secondary colour / fog coordinate
// arrays (2.8), for api/get.cpp to return.
#pragma once
#include <GL/gl.h>

#include "state/context.h"

namespace glshim {

struct VertexFeatureValues {
    double v[4] = {0, 0, 0, 0};
    int n = 0;
    bool is_float = false;  // else an integer (enum, size, stride)
    bool is_color = false;  // 6.1.2: maps like a colour when read as an integer
};

// False when pname is none of these state names.
bool query_vertex_feature(const Context& ctx, GLenum pname, VertexFeatureValues& out);

}  // namespace glshim
