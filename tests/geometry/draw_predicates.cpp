// validate::drawPredicates: what the lighting enums mean for assembly and the backends, case by
// case as GL 2.1 states it (§2.14.1 two-sided lighting and separate specular, §2.14.7 flat
// shading, §3.9 color sum), over every combination of the inputs.
#include <GL/gl.h>
#include <gtest/gtest.h>

#include "state/lighting_state.hpp"
#include "validate/draw_predicates.hpp"

namespace {

using glshim::state::LightingGroup;
using glshim::validate::DrawPredicates;
using glshim::validate::drawPredicates;

struct Inputs {
    bool lighting, twoSide, separate, localViewer, flat, colorSum;
};

DrawPredicates of(const Inputs& in) {
    LightingGroup g;
    g.lightingEnabled = in.lighting;
    g.twoSide = in.twoSide;
    g.colorControl = in.separate ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR;
    g.localViewer = in.localViewer;
    g.shadeModel = in.flat ? GL_FLAT : GL_SMOOTH;
    return drawPredicates(g, in.colorSum);
}

// Unlit, the light model says nothing: no faces, no lit secondary color, no local viewer
// (GL 2.1 §2.14.1 applies only with lighting enabled); the secondary color is the program's and
// reaches the fragments only with GL_COLOR_SUM (§3.9).
TEST(DrawPredicates, UnlitIgnoresTheLightModel) {
    const DrawPredicates p = of({false, true, true, true, false, false});
    EXPECT_FALSE(p.lit);
    EXPECT_FALSE(p.twoSided);
    EXPECT_FALSE(p.litSecondary);
    EXPECT_FALSE(p.localViewer);
    EXPECT_FALSE(p.colorSum);
    EXPECT_TRUE(of({false, true, true, true, false, true}).colorSum);
}

// Lit, color sum always applies and GL_COLOR_SUM is ignored (GL 2.1 §3.9); under SINGLE_COLOR
// the secondary color is (0, 0, 0), so only separate specular makes the sum change a fragment.
TEST(DrawPredicates, LitColorSumFollowsSeparateSpecularNotTheEnable) {
    EXPECT_FALSE(of({true, false, false, false, false, true}).colorSum);
    EXPECT_TRUE(of({true, false, true, false, false, false}).colorSum);
    EXPECT_TRUE(of({true, false, true, false, false, false}).litSecondary);
    EXPECT_FALSE(of({true, false, false, false, false, false}).litSecondary);
}

TEST(DrawPredicates, LitTwoSidedAndLocalViewerFollowTheLightModel) {
    EXPECT_TRUE(of({true, true, false, false, false, false}).twoSided);
    EXPECT_FALSE(of({true, false, false, false, false, false}).twoSided);
    EXPECT_TRUE(of({true, false, false, true, false, false}).localViewer);
    EXPECT_FALSE(of({true, false, false, false, false, false}).localViewer);
}

// Flat shading is a property of the draw, lit or not (GL 2.1 §2.14.7).
TEST(DrawPredicates, FlatFollowsTheShadeModelLitOrNot) {
    EXPECT_TRUE(of({false, false, false, false, true, false}).flat);
    EXPECT_TRUE(of({true, false, false, false, true, false}).flat);
    EXPECT_FALSE(of({true, false, false, false, false, false}).flat);
}

// Every one of the 64 combinations: each predicate depends on its own inputs only.
TEST(DrawPredicates, EveryCombination) {
    for (unsigned bits = 0; bits < 64; ++bits) {
        const Inputs in{(bits & 1) != 0, (bits & 2) != 0, (bits & 4) != 0,
                        (bits & 8) != 0, (bits & 16) != 0, (bits & 32) != 0};
        const DrawPredicates p = of(in);
        SCOPED_TRACE(bits);
        EXPECT_EQ(p.lit, in.lighting);
        EXPECT_EQ(p.twoSided, in.lighting && in.twoSide);
        EXPECT_EQ(p.litSecondary, in.lighting && in.separate);
        EXPECT_EQ(p.localViewer, in.lighting && in.localViewer);
        EXPECT_EQ(p.flat, in.flat);
        EXPECT_EQ(p.colorSum, in.lighting ? in.separate : in.colorSum);
    }
}

}  // namespace
