// GluLibrary: `gls-replay --glu LIBGLU.so` runs a stream's GLU calls in a real
// libGLU (Debian's, or glu_subset's), loaded after the backend was loaded
// RTLD_GLOBAL so that libGLU's GL calls land in the backend under test.
#pragma once
#include <GL/glu.h>

#include <string>

#include "glu_backend.h"

namespace glshim::conformance {

class GluLibrary final : public GluBackend {
public:
    ~GluLibrary() override;
    bool open(const std::string& path, std::string& error);

#define GLS_GLU_CALL(name, params, args) void name params override;
#include "glu_calls.inc"
#undef GLS_GLU_CALL

private:
    void* handle_ = nullptr;
    GLUquadric* quadric_ = nullptr;
    decltype(&::gluPerspective) perspective_ = nullptr;
    decltype(&::gluLookAt) look_at_ = nullptr;
    decltype(&::gluOrtho2D) ortho2d_ = nullptr;
    decltype(&::gluPickMatrix) pick_matrix_ = nullptr;
    decltype(&::gluNewQuadric) new_quadric_ = nullptr;
    decltype(&::gluDeleteQuadric) delete_quadric_ = nullptr;
    decltype(&::gluQuadricDrawStyle) draw_style_ = nullptr;
    decltype(&::gluQuadricNormals) normals_ = nullptr;
    decltype(&::gluQuadricOrientation) orientation_ = nullptr;
    decltype(&::gluQuadricTexture) texture_ = nullptr;
    decltype(&::gluSphere) sphere_ = nullptr;
    decltype(&::gluCylinder) cylinder_ = nullptr;
    decltype(&::gluDisk) disk_ = nullptr;
    decltype(&::gluPartialDisk) partial_disk_ = nullptr;
    decltype(&::gluBuild1DMipmaps) build1d_ = nullptr;
    decltype(&::gluBuild2DMipmaps) build2d_ = nullptr;
    decltype(&::gluBuild3DMipmaps) build3d_ = nullptr;
    decltype(&::gluBuild1DMipmapLevels) build1d_levels_ = nullptr;
    decltype(&::gluBuild2DMipmapLevels) build2d_levels_ = nullptr;
    decltype(&::gluBuild3DMipmapLevels) build3d_levels_ = nullptr;
};

}  // namespace glshim::conformance
