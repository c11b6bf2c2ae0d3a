// GL_WIN_phong_shading: the lighting equation of 2.14.1 evaluated at every
// fragment from the interpolated eye-space normal (var[4..6], renormalised;
// the pipeline negates it for back faces of two-sided lighting) and eye-space
// position (VaryingLayout::eye); var[0..3] carries the vertex colour for colour
// material. The same templates as the vertex routines (tnl/lighting_eval.h),
// instantiated for the key of the draw, one face at a time: the front draw
// state shades with the front material, the back one (two-sided lighting)
// with the back material.
#include "tnl/phong.h"

#include <array>
#include <utility>

#include "tnl/lighting.h"
#include "fragment/block.h"
#include "tnl/lighting_eval.h"

namespace glshim::tnl {

namespace {

struct PhongFace {
    const LightingSnapshot* snapshot;
    int face;    // material used: 0 front, 1 back
    int normal;  // varying index of the eye-space normal (VaryingLayout::normal)
    int eye;     // varying index of the eye-space position
};

// What the draw states keep alive: the snapshot and the two face records.
struct PhongState {
    std::shared_ptr<const LightingSnapshot> snapshot;
    PhongFace faces[2];
};

// One lane: the lighting equation at the fragment's interpolated normal and
// position; var[0..3] is the vertex colour (colour material).
template <LightKind K, bool Spec, bool Spot, bool Atten, bool Cm>
inline void phong_lane(const PhongFace& pf, const fragment::FragBlock& b, int l, float rgba[4]) {
    const LightingSnapshot& s = *pf.snapshot;
    LightSums o;
    if constexpr (K != LightKind::AmbientOnly) {
        glm::vec3 n = normalize_or_zero(glm::vec3(b.var[pf.normal][l], b.var[pf.normal + 1][l], b.var[pf.normal + 2][l]));
        glm::vec3 V(b.var[pf.eye][l], b.var[pf.eye + 1][l], b.var[pf.eye + 2][l]);
        const float shin[2] = {s.face[size_t(pf.face)].material.shininess, 0.0f};
        accumulate_lights<K, Spec, Spot, Atten, false>(s, n, V, shin, o);
    }
    FaceView m = Cm ? material_view(s, pf.face, glm::vec4(b.var[0][l], b.var[1][l], b.var[2][l], b.var[3][l]))
                    : s.face[size_t(pf.face)].view;
    glm::vec4 c, unused;
    combine<Spec, Spot || Atten>(m, o, 0, s.output, c, unused);
    rgba[0] = c.r;
    rgba[1] = c.g;
    rgba[2] = c.b;
    rgba[3] = c.a;
}

// The shading stage of a Phong routine: every live lane of the block.
template <LightKind K, bool Spec, bool Spot, bool Atten, bool Cm>
void phong_block(const void* user, fragment::FragBlock& b) {
    const PhongFace& pf = *static_cast<const PhongFace*>(user);
    for (uint64_t m = b.mask; m; m &= m - 1) {
        const int l = __builtin_ctzll(m);
        float rgba[4];
        phong_lane<K, Spec, Spot, Atten, Cm>(pf, b, l, rgba);
        for (int c = 0; c < 4; ++c) b.color[c][l] = rgba[c];
    }
}

constexpr int kNumShaders = 3 * 16;

constexpr int shader_index(const LightingKey& k) {
    return k.kind * 16 + (k.specular ? 8 : 0) + (k.spot ? 4 : 0) + (k.attenuation ? 2 : 0) + (k.color_material ? 1 : 0);
}

template <size_t I>
constexpr fragment::BlockShadeFn shader_entry() {
    constexpr int kind = int(I) / 16;
    constexpr bool spec = kind != 0 && ((I >> 3) & 1);
    constexpr bool spot = kind == 2 && ((I >> 2) & 1);
    constexpr bool atten = kind == 2 && ((I >> 1) & 1);
    constexpr bool cm = I & 1;
    return &phong_block<LightKind(kind), spec, spot, atten, cm>;
}

template <size_t... I>
constexpr std::array<fragment::BlockShadeFn, sizeof...(I)> make_shaders(std::index_sequence<I...>) {
    return {shader_entry<I>()...};
}

constexpr std::array<fragment::BlockShadeFn, kNumShaders> kShaders =
    make_shaders(std::make_index_sequence<kNumShaders>{});

}  // namespace

fragment::BlockShadeFn phong_shader(const LightingKey& key) { return kShaders[size_t(shader_index(key))]; }

void setup_phong(const Context& ctx, raster::DrawState& front, raster::DrawState& back) {
    const LightingChoice& choice = ctx.derived.lighting;
    if (!choice.snapshot) return;  // lighting off: smooth shading
    LightingKey key = lighting_key_from(ctx, *choice.snapshot);
    auto st = std::make_shared<PhongState>();
    st->snapshot = choice.snapshot;
    const int nrm = front.layout.normal, eye = front.layout.eye;
    st->faces[0] = {st->snapshot.get(), 0, nrm, eye};
    st->faces[1] = {st->snapshot.get(), 1, nrm, eye};
    fragment::BlockShadeFn fn = phong_shader(key);
    front.shade = fn;
    front.shade_user = &st->faces[0];
    front.shade_owner = st;
    back.shade = fn;
    back.shade_user = &st->faces[choice.two_sided ? 1 : 0];
    back.shade_owner = st;
}

}  // namespace glshim::tnl
