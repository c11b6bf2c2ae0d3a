#include "models.h"

namespace glshim_demo {

Model make_house() {
    Model m;
    m.name = "house";
    const glm::vec3 wall(0.93f, 0.82f, 0.58f), roof(0.72f, 0.24f, 0.18f), door(0.45f, 0.27f, 0.14f),
        glass(0.45f, 0.66f, 0.86f), brick(0.62f, 0.3f, 0.24f);
    // The body: the gable pentagon extruded front (+z) to back; the two sloping
    // sides are the roof.
    m.prism_z({{-2.0f, 0.0f}, {2.0f, 0.0f}, {2.0f, 2.5f}, {0.0f, 3.7f}, {-2.0f, 2.5f}}, -1.6f, 1.6f, wall,
              [&](size_t i) { return i == 2 || i == 3 ? roof : wall; });
    m.box({-0.4f, 0.0f, 1.6f}, {0.4f, 1.55f, 1.68f}, door, kPartDoor);
    for (float x : {-1.3f, 1.3f}) m.box({x - 0.35f, 1.0f, 1.6f}, {x + 0.35f, 1.8f, 1.66f}, glass, kPartGlass);
    for (float x : {-2.06f, 2.0f}) m.box({x, 1.0f, -0.55f}, {x + 0.06f, 1.8f, 0.55f}, glass, kPartGlass);
    m.box({0.8f, 2.9f, -0.8f}, {1.3f, 4.1f, -0.3f}, brick, kPartChimney);
    return m;
}

Model make_temple() {
    Model m;
    m.name = "temple";
    const glm::vec3 marble(0.94f, 0.92f, 0.86f), step(0.78f, 0.76f, 0.72f), roof(0.76f, 0.42f, 0.3f),
        cella(0.86f, 0.8f, 0.68f);
    // Stylobate: three steps.
    for (int s = 0; s < 3; ++s) {
        const float hx = 3.6f - 0.2f * float(s), hz = 5.1f - 0.2f * float(s), y = 0.25f * float(s);
        m.box({-hx, y, -hz}, {hx, y + 0.25f, hz}, step);
    }
    // The peristyle: 6 columns on the ends, 9 along each side (corners shared).
    auto col = [&](float x, float z) {
        m.column({x, 0.75f, z}, 0.27f, 2.85f, 12, marble);
        m.box({x - 0.38f, 3.6f, z - 0.38f}, {x + 0.38f, 3.75f, z + 0.38f}, marble);  // abacus
    };
    for (int i = 0; i < 6; ++i)
        for (float z : {-4.4f, 4.4f}) col(-2.75f + 1.1f * float(i), z);
    for (int j = 1; j < 8; ++j)
        for (float x : {-2.75f, 2.75f}) col(x, -4.4f + 1.1f * float(j));
    m.box({-1.8f, 0.75f, -3.3f}, {1.8f, 3.75f, 3.3f}, cella);
    // Entablature and the pediment roof (gable to the front).
    m.box({-3.15f, 3.75f, -4.85f}, {3.15f, 4.4f, 4.85f}, marble);
    m.prism_z({{-3.3f, 4.4f}, {3.3f, 4.4f}, {0.0f, 5.5f}}, -5.0f, 5.0f, marble,
              [&](size_t i) { return i == 0 ? marble : roof; });
    return m;
}

}  // namespace glshim_demo
