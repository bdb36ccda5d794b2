// Selection mode keeps working through the forward backend (issue 4): the driver still sees every
// primitive glshim lights, so glRenderMode(GL_SELECT) reports the named objects that were hit.
#include <GL/gl.h>
#include <gtest/gtest.h>

#include "glshim/glshim.h"

namespace {

void litQuad(float x0, float x1) {
    glBegin(GL_QUADS);
    glNormal3f(0, 0, 1);
    glVertex2f(x0, -0.5f);
    glVertex2f(x1, -0.5f);
    glVertex2f(x1, 0.5f);
    glVertex2f(x0, 0.5f);
    glEnd();
}

TEST(ForwardBackend, SelectionModeReportsTheHitNames) {
    GlshimContextDesc desc{GLSHIM_BACKEND_FORWARD, 32, 32};
    GlshimContext* c = glshimCreateContext(&desc);
    ASSERT_NE(c, nullptr);
    glshimMakeCurrent(c);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    GLuint buffer[64] = {};
    glSelectBuffer(64, buffer);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(0);
    glLoadName(7);
    litQuad(-0.9f, -0.1f);  // inside the view volume
    glLoadName(8);
    litQuad(2.0f, 3.0f);    // outside it: no hit
    glLoadName(9);
    litQuad(0.1f, 0.9f);
    const GLint hits = glRenderMode(GL_RENDER);
    ASSERT_EQ(hits, 2);
    // Each hit record: name count, min z, max z, names.
    EXPECT_EQ(buffer[0], 1u);
    EXPECT_EQ(buffer[3], 7u);
    EXPECT_EQ(buffer[4], 1u);
    EXPECT_EQ(buffer[7], 9u);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    glshimMakeCurrent(nullptr);
    glshimDestroyContext(c);
}

}  // namespace
