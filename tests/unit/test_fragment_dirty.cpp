// Issue 9 point 1: a glTranslate or a glColor between draws rebuilds nothing on
// the fragment side (the same DrawState object, so no key, no parameters, no
// allocation); a fragment-state change does; equal keys share one routine.
#include <gtest/gtest.h>

#include "fragment/routine.h"
#include "gl_fixture.h"
#include "state/context.h"
#include "state/keys.h"

namespace {

class FragmentDirty : public glshim_test::GLTest {
protected:
    glshim::Context& ctx() { return *glshim::current_context(); }
    void tri() {
        glBegin(GL_TRIANGLES);
        glVertex2f(2, 2);
        glVertex2f(40, 4);
        glVertex2f(10, 40);
        glEnd();
    }
};

TEST_F(FragmentDirty, TranslateAndColourRebuildNothingOnTheFragmentSide) {
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    tri();
    const glshim::raster::DrawState* before = ctx().derived.draw_state[0].get();
    ASSERT_NE(before, nullptr);
    for (int i = 0; i < 10; ++i) {
        glTranslatef(0.5f, 0.25f, 0.0f);
        glColor4f(0.1f * float(i), 0.5f, 0.2f, 0.5f);
        glRotatef(3.0f, 0, 0, 1);
        tri();
        EXPECT_EQ(ctx().derived.draw_state[0].get(), before) << "after glTranslate/glColor " << i;
    }
    // A fragment-state change does rebuild it.
    glDepthFunc(GL_LEQUAL);
    tri();
    EXPECT_NE(ctx().derived.draw_state[0].get(), before);
}

TEST_F(FragmentDirty, FragmentStateChangesLeaveTheLightingChoiceAlone) {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    tri();
    const auto* snapshot = ctx().derived.lighting.snapshot.get();
    ASSERT_NE(snapshot, nullptr);
    glBlendFunc(GL_ONE, GL_ONE);
    glEnable(GL_BLEND);
    glAlphaFunc(GL_GREATER, 0.5f);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glFogf(GL_FOG_DENSITY, 0.5f);
    glEnable(GL_FOG);
    glPointSize(3.0f);
    glLineWidth(2.0f);
    glViewport(0, 0, W / 2, H / 2);
    tri();
    EXPECT_EQ(ctx().derived.lighting.snapshot.get(), snapshot);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45.0f);  // a lighting change rebuilds it
    tri();
    EXPECT_NE(ctx().derived.lighting.snapshot.get(), snapshot);
}

TEST_F(FragmentDirty, EqualKeysShareOneRoutineAndUnusedStagesChangeNothing) {
    glshim::raster::DrawState a, b;
    a.depth_test = b.depth_test = true;
    b.alpha_test = true;  // GL_ALWAYS: not a stage
    b.alpha_func = glshim::raster::DepthFunc::Always;
    b.logic_op_enabled = false;
    b.logic_op = 3;
    b.blend = true;  // ONE, ZERO, ADD: not a stage
    const glshim::fragment::FragmentKey ka = glshim::fragment::fragment_key(a);
    const glshim::fragment::FragmentKey kb = glshim::fragment::fragment_key(b);
    EXPECT_TRUE(ka == kb);
    EXPECT_EQ(glshim::fragment::routine_for(ka), glshim::fragment::routine_for(kb));
    // Fog with density 0 is still fog (its key differs).
    glshim::raster::DrawState f = a;
    f.fog = glshim::fragment::FogMode::Exp;
    f.fog_density = 0.0f;
    f.layout = glshim::varying_layout(false, true, false);
    EXPECT_FALSE(glshim::fragment::fragment_key(f) == ka);
    // A stencil test that always passes and keeps is no stage either.
    glshim::raster::DrawState s = a;
    s.stencil_test = true;
    s.stencil_bits = 8;
    EXPECT_TRUE(glshim::fragment::fragment_key(s) == ka);
    s.stencil_zpass = glshim::fragment::StencilOp::Incr;
    EXPECT_FALSE(glshim::fragment::fragment_key(s) == ka);
}

}  // namespace
