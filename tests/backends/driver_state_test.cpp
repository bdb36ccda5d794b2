// The forward backend's lit draws leave the driver's state as the program set it (issue 4: restore
// what you touch), checked by asking the driver itself (OSMesa's own entry points): the driver
// holds the program's arrays, shade model and current values; glshim's own draws put back
// every array, color sum and current value they change.
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "glshim/glshim.h"

namespace {

struct Driver {
    GLboolean (*isEnabled)(GLenum) = nullptr;
    void (*getIntegerv)(GLenum, GLint*) = nullptr;
    void (*getFloatv)(GLenum, GLfloat*) = nullptr;
    void (*getPointerv)(GLenum, void**) = nullptr;
    void (*enableClientState)(GLenum) = nullptr;
    void (*normalPointer)(GLenum, GLsizei, const void*) = nullptr;
    void (*enable)(GLenum) = nullptr;
};

// The driver's own entry points (a dlopen of OSMesa would answer glshim's handle).
template <typename F>
F proc(const char* name) {
    return reinterpret_cast<F>(glshimDriverProcAddress(name));
}

Driver driver() {
    Driver d;
    d.isEnabled = proc<GLboolean (*)(GLenum)>("glIsEnabled");
    d.getIntegerv = proc<void (*)(GLenum, GLint*)>("glGetIntegerv");
    d.getFloatv = proc<void (*)(GLenum, GLfloat*)>("glGetFloatv");
    d.getPointerv = proc<void (*)(GLenum, void**)>("glGetPointerv");
    d.enableClientState = proc<void (*)(GLenum)>("glEnableClientState");
    d.normalPointer = proc<void (*)(GLenum, GLsizei, const void*)>("glNormalPointer");
    d.enable = proc<void (*)(GLenum)>("glEnable");
    return d;
}

// Everything the backend changes while drawing, as the driver reports it.
struct DriverState {
    std::vector<GLboolean> enables;
    std::vector<GLint> ints;
    std::array<GLfloat, 4> color{}, secondary{};
    std::vector<void*> pointers;
    bool operator==(const DriverState&) const = default;
};

DriverState read(const Driver& d) {
    DriverState s;
    for (GLenum cap : {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_SECONDARY_COLOR_ARRAY,
                       GL_TEXTURE_COORD_ARRAY, GL_EDGE_FLAG_ARRAY, GL_INDEX_ARRAY, GL_FOG_COORD_ARRAY, GL_COLOR_SUM,
                       GL_LIGHTING, GL_LIGHT0, GL_COLOR_MATERIAL, GL_NORMALIZE})
        s.enables.push_back(d.isEnabled(cap));
    for (GLenum p : {GL_ARRAY_BUFFER_BINDING, GL_CLIENT_ACTIVE_TEXTURE, GL_SHADE_MODEL, GL_VERTEX_ARRAY_SIZE,
                     GL_VERTEX_ARRAY_STRIDE, GL_COLOR_ARRAY_SIZE, GL_NORMAL_ARRAY_TYPE, GL_NORMAL_ARRAY_STRIDE}) {
        GLint v = -1;
        d.getIntegerv(p, &v);
        s.ints.push_back(v);
    }
    d.getFloatv(GL_CURRENT_COLOR, s.color.data());
    d.getFloatv(GL_CURRENT_SECONDARY_COLOR, s.secondary.data());
    for (GLenum p : {GL_VERTEX_ARRAY_POINTER, GL_NORMAL_ARRAY_POINTER, GL_COLOR_ARRAY_POINTER,
                     GL_TEXTURE_COORD_ARRAY_POINTER}) {
        void* v = nullptr;
        d.getPointerv(p, &v);
        s.pointers.push_back(v);
    }
    return s;
}

// A current forward context whose program set a normal array and current colors.
struct ForwardContext {
    GlshimContext* c = nullptr;
    Driver d;
    ForwardContext() {
        GlshimContextDesc desc{GLSHIM_BACKEND_FORWARD, 32, 32};
        c = glshimCreateContext(&desc);
        d = driver();
        if (!c || !d.isEnabled) return;
        glshimMakeCurrent(c);
        static const GLfloat normals[12] = {};
        glEnableClientState(GL_NORMAL_ARRAY);
        glNormalPointer(GL_FLOAT, 12, normals);
        glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
        glSecondaryColor3f(0.1f, 0.2f, 0.3f);
    }
    // The driver's state once glshim brought its copy of the program's state up to date (a
    // forwarded command does).
    DriverState synced() const {
        glFlush();
        return read(d);
    }
    ~ForwardContext() {
        glshimMakeCurrent(nullptr);
        if (c) glshimDestroyContext(c);
    }
    ForwardContext(const ForwardContext&) = delete;
    ForwardContext& operator=(const ForwardContext&) = delete;
};

TEST(ForwardBackend, DriverStateIsUnchangedByLitDraws) {
    const ForwardContext fc;
    ASSERT_NE(fc.c, nullptr);
    const Driver& d = fc.d;
    ASSERT_NE(d.isEnabled, nullptr) << "OSMesa's own entry points";

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);  // uses color sum and secondary arrays
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    const GLfloat spec[4] = {1, 1, 1, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glShadeModel(GL_FLAT);
    const DriverState before = fc.synced();
    EXPECT_EQ(before.ints[2], GL_FLAT) << "the driver's shade model is the program's";
    EXPECT_EQ(before.enables[1], GL_TRUE) << "the driver's normal array is the program's";
    for (GLenum mode : {GL_TRIANGLES, GL_QUADS, GL_LINES, GL_POINTS, GL_POLYGON}) {
        glBegin(mode);
        glNormal3f(0, 0, 1);
        glVertex2f(-1, -1);
        glVertex2f(1, -1);
        glVertex2f(1, 1);
        glVertex2f(-1, 1);
        glEnd();
    }
    const DriverState after = read(d);
    EXPECT_TRUE(before == after);
    EXPECT_EQ(after.enables[9], GL_FALSE) << "the driver's GL_LIGHTING stays off";
    EXPECT_EQ(glIsEnabled(GL_LIGHTING), GL_TRUE) << "the program sees its own GL_LIGHTING";
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// The same for draws the driver rasterizes from the program's own arrays (smooth, one-sided):
// glshim's client arrays, color sum, current texture coordinate and edge flag go back as found.
TEST(ForwardBackend, DriverStateIsUnchangedByDirectDraws) {
    const ForwardContext fc;
    ASSERT_NE(fc.c, nullptr);
    const Driver& d = fc.d;
    ASSERT_NE(d.isEnabled, nullptr) << "OSMesa's own entry points";

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const GLfloat spec[4] = {1, 1, 1, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    static const GLfloat positions[12] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
    static const GLfloat program_normals[12] = {0, 0, 1, 0, 0.5f, 1, 0.5f, 0, 1, 0, 0, 1};
    static const GLfloat texCoords[8] = {0, 0, 1, 0, 1, 1, 0, 1};
    static const GLboolean edges[4] = {GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE};
    glTexCoord2f(0.5f, 0.25f);
    glEdgeFlag(GL_FALSE);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, positions);
    glEnableClientState(GL_NORMAL_ARRAY);
    glNormalPointer(GL_FLOAT, 0, program_normals);
    const DriverState before = fc.synced();
    EXPECT_EQ(before.pointers[0], static_cast<const void*>(positions)) << "the driver holds the program's arrays";
    EXPECT_EQ(before.pointers[1], static_cast<const void*>(program_normals));
    for (GLenum mode : {GL_TRIANGLES, GL_POINTS, GL_TRIANGLE_STRIP}) glDrawArrays(mode, 0, 4);
    EXPECT_TRUE(before == read(d));
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, texCoords);
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    glEdgeFlagPointer(0, edges);
    const DriverState before2 = fc.synced();
    for (GLenum mode : {GL_TRIANGLES, GL_QUADS, GL_LINES, GL_POINTS, GL_POLYGON, GL_TRIANGLE_STRIP, GL_LINE_LOOP})
        glDrawArrays(mode, 0, 4);
    const DriverState after = read(d);
    EXPECT_TRUE(before2 == after);
    // The arrays' last values (texture coordinate (0,1), edge flag TRUE) do not stay behind.
    GLfloat texCoord[4] = {-1, -1, -1, -1};
    d.getFloatv(GL_CURRENT_TEXTURE_COORDS, texCoord);
    EXPECT_EQ(texCoord[0], 0.5f) << "the driver's current texture coordinate is the program's";
    EXPECT_EQ(texCoord[1], 0.25f);
    GLint edge = -1;
    d.getIntegerv(GL_EDGE_FLAG, &edge);
    EXPECT_EQ(edge, GL_FALSE) << "the driver's current edge flag is the program's";
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// Immediate mode glshim passes to the driver (lighting off) leaves the driver the current values
// of its last vertex: the program's next glColor reaches the driver even where it equals the value
// glshim gave before the block.
TEST(ForwardBackend, CurrentValuesAfterPassedThroughBlocksReachTheDriver) {
    const ForwardContext fc;
    ASSERT_NE(fc.c, nullptr);
    const Driver& d = fc.d;
    ASSERT_NE(d.isEnabled, nullptr) << "OSMesa's own entry points";

    glColor4f(1, 1, 1, 1);
    glNormal3f(0, 0, 1);
    EXPECT_EQ(fc.synced().color, (std::array<GLfloat, 4>{1, 1, 1, 1}));
    glBegin(GL_TRIANGLES);
    glColor4f(1, 0, 0, 1);
    glNormal3f(1, 0, 0);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glVertex2f(1, 1);
    glEnd();
    glColor4f(1, 1, 1, 1);
    glNormal3f(0, 0, 1);
    EXPECT_EQ(fc.synced().color, (std::array<GLfloat, 4>{1, 1, 1, 1})) << "the program's white, not the block's red";
    GLfloat normal[3] = {-1, -1, -1};
    d.getFloatv(GL_CURRENT_NORMAL, normal);
    EXPECT_EQ(normal[0], 0.0f) << "the driver's current normal is the program's";
    EXPECT_EQ(normal[2], 1.0f);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

}  // namespace
