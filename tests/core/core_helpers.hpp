// Helpers of the core backend tests: headless renders, per-pixel comparison away from edges, the driver's own entry points.
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "glshim/glshim.h"

namespace glshim::test {

inline constexpr int kSize = 128;

// OSMesa itself is in the process (the tests' contexts are OSMesa's).
inline void* osmesaLibrary() {
    static void* h = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_GLOBAL);
    return h;
}

// The driver's own entry point, so a test can look at (and change) driver state behind glshim's
// back: a dlopen'ed GL library answers glshim's own handle, so ask glshim for the driver's.
template <typename F>
F driverProc(const char* name) {
    return osmesaLibrary() ? reinterpret_cast<F>(glshimDriverProcAddress(name)) : nullptr;
}

inline GLint driverInt(GLenum pname) {
    static auto getIntegerv = driverProc<void (*)(GLenum, GLint*)>("glGetIntegerv");
    GLint v = -1;
    getIntegerv(pname, &v);
    return v;
}

struct Image {
    int width = 0, height = 0;
    std::vector<unsigned char> rgba;
    const unsigned char* at(int x, int y) const {
        return &rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4];
    }
};

inline Image readBack(int w = kSize, int h = kSize) {
    Image img;
    img.width = w;
    img.height = h;
    img.rgba.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4, 0);
    EXPECT_EQ(glshimReadPixels(0, 0, w, h, img.rgba.data()), 1);
    return img;
}

// Renders scene into a new headless context of the given backend and reads it back.
template <typename Scene>
Image renderWith(GlshimBackend backend, Scene scene, int w = kSize, int h = kSize) {
    GlshimContextDesc desc{backend, w, h};
    GlshimContext* ctx = glshimCreateContext(&desc);
    EXPECT_NE(ctx, nullptr) << "no headless context for backend " << backend;
    if (!ctx) return Image{};
    glshimMakeCurrent(ctx);
    scene();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    Image img = readBack(w, h);
    glshimMakeCurrent(nullptr);
    glshimDestroyContext(ctx);
    return img;
}

struct Comparison {
    int compared = 0;   // pixels away from coverage edges
    int masked = 0;     // pixels next to a coverage edge (3x3 neighbourhood not uniform), not compared
    int differing = 0;  // compared pixels with a channel off by more than the tolerance
    int maxDelta = 0;   // over the compared pixels
    int covered = 0;    // compared pixels something was drawn on
    double fraction() const { return compared ? static_cast<double>(differing) / compared : 0.0; }
};

// Coverage is the alpha byte: the scenes clear to alpha 0 and give each object its own alpha,
// so object silhouettes and overlaps are edges too.
inline Comparison compareAwayFromEdges(const Image& a, const Image& b, int tolerance = 1) {
    Comparison c;
    if (a.width != b.width || a.height != b.height || a.rgba.empty()) return c;
    auto uniform = [](const Image& img, int x, int y) {
        const unsigned char cov = img.at(x, y)[3];
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int nx = x + dx, ny = y + dy;
                if (nx < 0 || ny < 0 || nx >= img.width || ny >= img.height) continue;
                if (img.at(nx, ny)[3] != cov) return false;
            }
        return true;
    };
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            if (!uniform(a, x, y) || !uniform(b, x, y) || a.at(x, y)[3] != b.at(x, y)[3]) {
                ++c.masked;
                continue;
            }
            ++c.compared;
            if (a.at(x, y)[3] != 0) ++c.covered;
            int delta = 0;
            for (int k = 0; k < 4; ++k) delta = std::max(delta, std::abs(int(a.at(x, y)[k]) - int(b.at(x, y)[k])));
            c.maxDelta = std::max(c.maxDelta, delta);
            if (delta > tolerance) ++c.differing;
        }
    return c;
}

// Writes a, b and |a - b| (amplified) as PNGs beside the test, for a failed comparison.
inline void writeDiffImages(const std::string& stem, const Image& a, const Image& b) {
    glshimWritePNG((stem + "_forward.png").c_str(), a.width, a.height, a.rgba.data());
    glshimWritePNG((stem + "_core.png").c_str(), b.width, b.height, b.rgba.data());
    std::vector<unsigned char> d(a.rgba.size());
    for (std::size_t i = 0; i < d.size(); i += 4) {
        for (std::size_t k = 0; k < 3; ++k) d[i + k] = static_cast<unsigned char>(std::min(255, 32 * std::abs(int(a.rgba[i + k]) - int(b.rgba[i + k]))));
        d[i + 3] = 255;
    }
    glshimWritePNG((stem + "_diff.png").c_str(), a.width, a.height, d.data());
}

}  // namespace glshim::test
