// glshim_mesa_oracle: random scenes lit by Mesa's fixed function in OSMesa, a second opinion (spec notes §10).
//
// Links only OSMesa (never glshim): every gl* call here reaches Mesa.
//
//   glshim_mesa_oracle --first S --count N --vertices V [--edge-cases] [--feedback] --out FILE
//       lights scenes randomScene(S..S+N-1, {V, edge-cases}) and writes the results file
//       (oracle_protocol.hpp); --feedback takes the primary colors from feedback mode
//   glshim_mesa_oracle --dump SEED --vertices V [--edge-cases] [--feedback]
//       prints one scene's Mesa colors as text (for investigating a disagreement)
//   glshim_mesa_oracle --deviation NAME      runs one deviation probe (oracle_deviations.cpp)
//   glshim_mesa_oracle --list-deviations
#include <GL/gl.h>
#include <GL/glext.h>

#include <stdlib.h>  // setenv, unsetenv (POSIX)

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "common/random_scene.hpp"
#include "mesa_lighter.hpp"
#include "oracle_deviations.hpp"
#include "oracle_protocol.hpp"

namespace {

using glshim::test::mesa::MesaLighter;
using glshim::test::mesa::MesaVertexColors;
namespace scene = glshim::test::scene;

using glshim::test::mesa::PrimarySource;

std::vector<MesaVertexColors> lightScene(MesaLighter& lighter, const scene::Scene& s,
                                         PrimarySource source) {
    scene::applyScene(s);
    return lighter.light(s.vertexCount(), s.positions.data(), s.normals.data(),
                         s.colors.empty() ? nullptr : s.colors.data(), source);
}

int runScenes(std::uint32_t first, std::uint32_t count, int vertices, bool edge,
              PrimarySource source, const std::string& outPath) {
    if (vertices <= 0 || vertices > MesaLighter::kMaxVertices) {
        std::fprintf(stderr, "--vertices must be in 1..%d\n", MesaLighter::kMaxVertices);
        return 2;
    }
    MesaLighter lighter;
    if (!lighter.ok()) {
        std::fprintf(stderr, "cannot create an OSMesa context with a GL_FLOAT framebuffer\n");
        return 3;
    }
    std::FILE* f = std::fopen(outPath.c_str(), "wb");
    if (f == nullptr) {
        std::fprintf(stderr, "cannot write %s\n", outPath.c_str());
        return 4;
    }
    glshim::test::mesa::ResultsHeader header{};
    std::memcpy(header.magic, glshim::test::mesa::kResultsMagic, sizeof header.magic);
    header.firstSeed = first;
    header.sceneCount = count;
    header.vertices = static_cast<std::uint32_t>(vertices);
    header.allowEdgeCases = edge ? 1u : 0u;
    header.feedback = source == PrimarySource::Feedback ? 1u : 0u;
    bool ok = std::fwrite(&header, sizeof header, 1, f) == 1;
    const scene::Options opt{vertices, edge};
    std::vector<float> record;
    for (std::uint32_t k = 0; k < count && ok; ++k) {
        const std::uint32_t seed = first + k;
        const scene::Scene s = scene::randomScene(seed, opt);
        const auto colors = lightScene(lighter, s, source);
        glshim::test::mesa::SceneRecordHeader rh{seed, static_cast<std::uint32_t>(colors.size())};
        record.clear();
        for (const MesaVertexColors& c : colors) {
            for (const auto* part : {&c.frontPrimary, &c.frontSecondary, &c.backPrimary, &c.backSecondary}) {
                record.insert(record.end(), part->begin(), part->end());
            }
        }
        ok = std::fwrite(&rh, sizeof rh, 1, f) == 1 &&
             std::fwrite(record.data(), sizeof(float), record.size(), f) == record.size();
    }
    ok = (std::fclose(f) == 0) && ok;
    if (!ok) {
        std::fprintf(stderr, "write to %s failed\n", outPath.c_str());
        return 4;
    }
    const GLenum err = glGetError();
    if (err != GL_NO_ERROR) {
        std::fprintf(stderr, "Mesa raised GL error 0x%x while lighting the scenes\n", err);
        return 5;
    }
    return 0;
}

int dumpScene(std::uint32_t seed, int vertices, bool edge, PrimarySource source) {
    MesaLighter lighter;
    if (!lighter.ok()) return 3;
    const scene::Scene s = scene::randomScene(seed, scene::Options{vertices, edge});
    std::printf("%s\n", scene::describe(s).c_str());
    const auto colors = lightScene(lighter, s, source);
    for (std::size_t i = 0; i < colors.size(); ++i) {
        const MesaVertexColors& c = colors[i];
        std::printf("v%zu", i);
        for (const auto* part : {&c.frontPrimary, &c.frontSecondary, &c.backPrimary, &c.backSecondary}) {
            std::printf(" |");
            for (float x : *part) std::printf(" %.7f", static_cast<double>(x));
        }
        std::printf("\n");
    }
    return 0;
}

void usage() {
    std::fprintf(stderr,
                 "usage: glshim_mesa_oracle --first S --count N --vertices V [--edge-cases] [--feedback]"
                 " --out FILE\n"
                 "       glshim_mesa_oracle --dump SEED --vertices V [--edge-cases] [--feedback]\n"
                 "       glshim_mesa_oracle --deviation NAME | --list-deviations\n");
}

}  // namespace

int main(int argc, char** argv) {
    // The deviations this oracle is known for are llvmpipe's, with its LLVM vertex path; softpipe
    // or DRAW_USE_LLVM=0 (Mesa's shader interpreter) give different results (for instance NaN
    // from pow() of a negative spot cosine outside the cone). Pin the driver.
    setenv("GALLIUM_DRIVER", "llvmpipe", 1);
    unsetenv("DRAW_USE_LLVM");
    std::uint32_t first = 0, count = 0, dumpSeed = 0;
    int vertices = 16;
    bool edge = false, dump = false;
    PrimarySource source = PrimarySource::Render;
    std::string out, deviation;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const bool hasValue = i + 1 < argc;
        if (a == "--first" && hasValue) {
            first = static_cast<std::uint32_t>(std::strtoul(argv[++i], nullptr, 10));
        } else if (a == "--count" && hasValue) {
            count = static_cast<std::uint32_t>(std::strtoul(argv[++i], nullptr, 10));
        } else if (a == "--vertices" && hasValue) {
            vertices = std::atoi(argv[++i]);
        } else if (a == "--edge-cases") {
            edge = true;
        } else if (a == "--feedback") {
            source = PrimarySource::Feedback;
        } else if (a == "--out" && hasValue) {
            out = argv[++i];
        } else if (a == "--dump" && hasValue) {
            dump = true;
            dumpSeed = static_cast<std::uint32_t>(std::strtoul(argv[++i], nullptr, 10));
        } else if (a == "--deviation" && hasValue) {
            deviation = argv[++i];
        } else if (a == "--list-deviations") {
            glshim::test::mesa::listDeviationProbes();
            return 0;
        } else {
            usage();
            return 2;
        }
    }
    if (!deviation.empty()) {
        if (glshim::test::mesa::runDeviationProbe(deviation)) return 0;
        std::fprintf(stderr, "unknown deviation %s\n", deviation.c_str());
        return 2;
    }
    if (dump) return dumpScene(dumpSeed, vertices, edge, source);
    if (out.empty()) {
        usage();
        return 2;
    }
    return runScenes(first, count, vertices, edge, source, out);
}
