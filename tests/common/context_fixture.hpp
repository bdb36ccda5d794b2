// GoogleTest fixture: a fresh null-backend glshim context, current for the duration of a test.
#pragma once

#include <GL/gl.h>
#include <gtest/gtest.h>

#include "glshim/glshim.h"

namespace glshim::test {

class ContextTest : public ::testing::Test {
protected:
    void SetUp() override {
        GlshimContextDesc desc{GLSHIM_BACKEND_NULL, 64, 64};
        ctx_ = glshimCreateContext(&desc);
        ASSERT_NE(ctx_, nullptr);
        ASSERT_EQ(glshimMakeCurrent(ctx_), 1);
    }
    void TearDown() override {
        glshimMakeCurrent(nullptr);
        glshimDestroyContext(ctx_);
    }
    GlshimContext* ctx_ = nullptr;
};

}  // namespace glshim::test
