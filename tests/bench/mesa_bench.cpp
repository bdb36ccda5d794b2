// Mesa llvmpipe's own fixed-function lighting of the bench scenes: OSMesa compatibility context, GL_RASTERIZER_DISCARD, glDrawArrays(GL_POINTS).
// Links only OSMesa. Run under glshim-run it measures glshim end-to-end (forward backend into llvmpipe).
// Output: one line per scene, "scene,Mvertices_per_second", then the same for immediate mode.
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "scenes.hpp"

int main(int argc, char** argv) {
    const std::size_t n = argc > 1 ? static_cast<std::size_t>(std::atol(argv[1])) : 1000000;
    const int reps = argc > 2 ? std::atoi(argv[2]) : 5;
    // Optional: one part only ("arrays", "immediate" or "list") and one scene ("S1"…), for profiling.
    const std::string part = argc > 3 ? argv[3] : "all";
    const std::string only = argc > 4 ? argv[4] : "";
    auto runs = [&](const char* p, const char* scene) { return (part == "all" || part == p) && (only.empty() || only == scene); };
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
    if (!ctx) return 1;
    std::vector<unsigned char> fb(64 * 64 * 4);
    if (!OSMesaMakeCurrent(ctx, fb.data(), GL_UNSIGNED_BYTE, 64, 64)) return 1;
    std::vector<float> pos, nrm;
    glshim::bench::benchVertices(n, pos, nrm);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(4, GL_FLOAT, 0, pos.data());
    glNormalPointer(GL_FLOAT, 0, nrm.data());
    glEnable(GL_RASTERIZER_DISCARD);
    // M vertices/s of the best of reps passes of one glDrawArrays(GL_POINTS), after a warm-up
    // pass (program compile).
    auto drawArraysRate = [&] {
        auto draw = [n] {
            glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(n));
            glFinish();
        };
        draw();
        double best = 1e30;
        for (int r = 0; r < reps; ++r) {
            const auto t0 = std::chrono::steady_clock::now();
            draw();
            best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        }
        return static_cast<double>(n) / best / 1e6;
    };
    for (const auto& s : glshim::bench::benchScenes()) {
        if (!runs("arrays", s.name)) continue;
        glshim::bench::applyBenchScene(s);
        std::printf("%s,%.2f\n", s.name, drawArraysRate());
    }
    // Immediate mode, the same scenes and vertices: one glNormal3fv and one glVertex3fv per
    // vertex between glBegin(GL_POINTS) and glEnd. Lines "<scene>-immediate,<Mvertices/s>".
    for (const auto& s : glshim::bench::benchScenes()) {
        if (!runs("immediate", s.name)) continue;
        glshim::bench::applyBenchScene(s);
        auto immediate = [&] {
            glBegin(GL_POINTS);
            for (std::size_t i = 0; i < n; ++i) {
                glNormal3fv(&nrm[3 * i]);
                glVertex3fv(&pos[4 * i]);
            }
            glEnd();
            glFinish();
        };
        immediate();  // warm-up
        double best = 1e30;
        for (int r = 0; r < reps; ++r) {
            const auto t0 = std::chrono::steady_clock::now();
            immediate();
            best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        }
        std::printf("%s-immediate,%.2f\n", s.name, static_cast<double>(n) / best / 1e6);
    }
    // A display list of the same glBegin … glEnd, replayed with the state unchanged (glshim
    // reuses the lit colors of the previous replay). Lines "<scene>-list,<Mvertices/s>".
    for (const auto& s : glshim::bench::benchScenes()) {
        if (!runs("list", s.name)) continue;
        glshim::bench::applyBenchScene(s);
        const GLuint list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        glBegin(GL_POINTS);
        for (std::size_t i = 0; i < n; ++i) {
            glNormal3fv(&nrm[3 * i]);
            glVertex3fv(&pos[4 * i]);
        }
        glEnd();
        glEndList();
        glCallList(list);  // warm-up (and the first lighting)
        glFinish();
        double best = 1e30;
        for (int r = 0; r < reps; ++r) {
            const auto t0 = std::chrono::steady_clock::now();
            glCallList(list);
            glFinish();
            best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        }
        glDeleteLists(list, 1);
        std::printf("%s-list,%.2f\n", s.name, static_cast<double>(n) / best / 1e6);
    }
    // The floor under glshim end to end: the same draw with lighting off and one RGBA color per
    // vertex from an array, which is what glshim's forward backend hands llvmpipe (positions and
    // lit colors). One line "unlit-colors,<Mvertices/s>".
    if (runs("unlit", "S1")) {
        std::vector<float> col(4 * n, 0.5f);
        glDisable(GL_LIGHTING);
        glDisableClientState(GL_NORMAL_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glColorPointer(4, GL_FLOAT, 0, col.data());
        const double rate = drawArraysRate();
        glDisableClientState(GL_COLOR_ARRAY);
        std::printf("unlit-colors,%.2f\n", rate);
    }
    OSMesaDestroyContext(ctx);
    return 0;
}
