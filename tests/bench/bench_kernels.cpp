// Google Benchmark of the lighting kernels on the bench scenes S1–S5: reference, exact and fast, one and all threads; errors; a triad roofline (issue 6).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <thread>
#include <memory>
#include <vector>

#include "kernels/reference.hpp"
#include "kernels/simd.hpp"
#include "scenes.hpp"

namespace {

using namespace glshim;

std::size_t vertexCount() {
    const char* v = std::getenv("GLSHIM_BENCH_VERTICES");
    return v ? static_cast<std::size_t>(std::max(1L, std::atol(v))) : 1000000;
}

state::LightingGroup groupOf(const bench::BenchScene& s) {
    state::LightingGroup g;
    g.lightingEnabled = true;
    for (std::size_t i = 0; i < s.lights.size(); ++i) {
        const bench::BenchLight& L = s.lights[i];
        state::Light& l = g.lights[i];
        l.ambient = {L.ambient[0], L.ambient[1], L.ambient[2], L.ambient[3]};
        l.diffuse = {L.diffuse[0], L.diffuse[1], L.diffuse[2], L.diffuse[3]};
        l.specular = {L.specular[0], L.specular[1], L.specular[2], L.specular[3]};
        l.position = {L.position[0], L.position[1], L.position[2], L.position[3]};
        l.spotDirection = {L.spotDirection[0], L.spotDirection[1], L.spotDirection[2]};
        l.spotExponent = L.spotExponent;
        l.spotCutoff = L.spotCutoff;
        l.constantAttenuation = L.k0;
        l.linearAttenuation = L.k1;
        l.quadraticAttenuation = L.k2;
        g.lightEnabled[i] = true;
    }
    for (auto& m : g.material) {
        m.ambient = {s.matAmbient[0], s.matAmbient[1], s.matAmbient[2], s.matAmbient[3]};
        m.diffuse = {s.matDiffuse[0], s.matDiffuse[1], s.matDiffuse[2], s.matDiffuse[3]};
        m.specular = {s.matSpecular[0], s.matSpecular[1], s.matSpecular[2], s.matSpecular[3]};
        m.emission = {s.matEmission[0], s.matEmission[1], s.matEmission[2], s.matEmission[3]};
        m.shininess = s.shininess;
    }
    g.modelAmbient = {s.modelAmbient[0], s.modelAmbient[1], s.modelAmbient[2], s.modelAmbient[3]};
    g.localViewer = s.localViewer;
    g.twoSide = s.twoSide;
    return g;
}

// One scene's SoA data and the outputs a draw needs (front primary; back primary when two-sided).
struct Fixture {
    bench::BenchScene scene;
    state::LightingGroup group;
    kernels::ReferenceInputs in;
    std::size_t n = 0;
    std::vector<float> soa[7];
    std::vector<float> out, oracle;
    kernels::VertexBatch batch;

    explicit Fixture(const bench::BenchScene& s) : scene(s), group(groupOf(s)), n(vertexCount()) {
        in.lighting = &group;
        in.normalizeEnabled = true;
        float m[16];
        bench::benchModelview(m);
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) in.modelview[c][r] = m[c * 4 + r];
        std::vector<float> pos, nrm;
        bench::benchVertices(n, pos, nrm);
        for (auto& v : soa) v.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            for (std::size_t k = 0; k < 4; ++k) soa[k][i] = pos[i * 4 + k];
            for (std::size_t k = 0; k < 3; ++k) soa[4 + k][i] = nrm[i * 3 + k];
        }
        batch.count = n;
        for (std::size_t k = 0; k < 4; ++k) batch.position[k] = {soa[k].data(), 1};
        for (std::size_t k = 0; k < 3; ++k) batch.normal[k] = {soa[4 + k].data(), 1};
        out.assign(8 * n, 0.0f);
        oracle.assign(8 * n, 0.0f);
        kernels::lightReference(in, batch, colors(oracle));
    }
    kernels::LitColors colors(std::vector<float>& buf) const {
        kernels::LitColors c;
        for (std::size_t k = 0; k < 4; ++k) {
            c.frontPrimary[k] = {buf.data() + k * n, 1};
            c.backPrimary[k] = {scene.twoSide ? buf.data() + (4 + k) * n : nullptr, 1};
        }
        return c;
    }
    // The bytes the SIMD kernel moves per vertex: the normal, the position (only its w when no
    // light is positional and the viewer is at infinity: the modelview is affine), and the front
    // (and back) primary color written.
    double bytesPerVertex() const {
        bool eyePosition = scene.localViewer;
        for (const bench::BenchLight& L : scene.lights) eyePosition = eyePosition || L.position[3] != 0.0f;
        return 12.0 + (eyePosition ? 16.0 : 4.0) + (scene.twoSide ? 32.0 : 16.0);
    }
};

std::vector<std::unique_ptr<Fixture>>& fixtures() {
    static std::vector<std::unique_ptr<Fixture>> f = [] {
        std::vector<std::unique_ptr<Fixture>> v;
        for (const auto& s : bench::benchScenes()) v.push_back(std::make_unique<Fixture>(s));
        return v;
    }();
    return f;
}

enum Kernel { kReference = 0, kExact = 1, kFast = 2 };
const char* kKernelNames[] = {"reference", "exact", "fast"};

void BM_Light(benchmark::State& st) {
    Fixture& f = *fixtures()[static_cast<std::size_t>(st.range(0))];
    const auto kernel = static_cast<Kernel>(st.range(1));
    const unsigned threads = st.range(2) ? kernels::threadsFromEnvironment() : 1;
    kernels::PreparedLighting prep;
    if (kernel != kReference && !prep.prepare(f.in, false, kernel == kFast ? kernels::Precision::Fast : kernels::Precision::Exact)) {
        st.SkipWithError("state not supported by the SIMD kernel");
        return;
    }
    const kernels::LitColors lc = f.colors(f.out);
    for (auto _ : st) {
        if (kernel == kReference) {
            if (threads > 1) {
                std::vector<std::thread> ts;
                const std::size_t chunk = (f.n + threads - 1) / threads;
                for (unsigned t = 0; t < threads; ++t)
                    ts.emplace_back([&, t] {
                        const std::size_t b = std::min(f.n, t * chunk), e = std::min(f.n, b + chunk);
                        kernels::VertexBatch sub = f.batch;
                        sub.count = e - b;
                        for (auto& p : sub.position) p.data += b;
                        for (auto& p : sub.normal) p.data += b;
                        kernels::LitColors o = lc;
                        for (auto& p : o.frontPrimary) p.data += b;
                        for (auto& p : o.backPrimary)
                            if (p.data) p.data += b;
                        kernels::lightReference(f.in, sub, o);
                    });
                for (auto& t : ts) t.join();
            } else {
                kernels::lightReference(f.in, f.batch, lc);
            }
        } else {
            prep.light(f.batch, lc, threads);
        }
        benchmark::ClobberMemory();
    }
    double worst = 0.0, sum = 0.0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < f.out.size(); ++i) {
        if (!f.scene.twoSide && i >= 4 * f.n) break;
        const double e = std::fabs(double(f.out[i]) - double(f.oracle[i]));
        worst = std::max(worst, e);
        sum += e;
        ++count;
    }
    st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()) * static_cast<std::int64_t>(f.n));
    st.counters["worst_err"] = worst;
    st.counters["mean_err"] = count ? sum / double(count) : 0.0;
    st.counters["threads"] = threads;
    st.counters["bytes_per_vertex"] = f.bytesPerVertex();
    st.SetLabel(std::string(f.scene.name) + "/" + kKernelNames[kernel] + "/" + (threads > 1 ? "all" : "one") + "/" +
                kernels::activeTargetName());
}

// Triad a = b + s·c (12 bytes per element, the STREAM count) over a working set of range(0)
// bytes: the bandwidth of one core for data resident where the kernels' data is, measured in the
// same run. Three sizes: inside the 2 MiB L2, the bench's own footprint (1M vertices: about
// 44-60 MB, which this machine's large L3 may hold), and far beyond any cache.
void BM_Triad(benchmark::State& st) {
    const std::size_t n = std::max<std::size_t>(static_cast<std::size_t>(st.range(0)) / 12, 1024);
    std::vector<float> a(n), b(n, 1.0f), c(n, 2.0f);
    for (auto _ : st) {
        for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + 0.5f * c[i];
        benchmark::DoNotOptimize(a.data());
        benchmark::ClobberMemory();
    }
    st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations()) * static_cast<std::int64_t>(n * 12));
    st.SetLabel(st.range(1) == 0 ? "l2" : st.range(1) == 1 ? "working-set" : "beyond-cache");
}

void registerAll() {
    const auto footprint = static_cast<std::int64_t>(vertexCount() * 44);  // S1: 44 bytes per vertex
    benchmark::RegisterBenchmark("triad", BM_Triad)->Args({3 << 19, 0})->Unit(benchmark::kMillisecond)->UseRealTime();
    benchmark::RegisterBenchmark("triad", BM_Triad)->Args({footprint, 1})->Unit(benchmark::kMillisecond)->UseRealTime();
    benchmark::RegisterBenchmark("triad", BM_Triad)
        ->Args({std::max<std::int64_t>(footprint * 16, 3 << 20), 2})
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    for (int s = 0; s < 5; ++s)
        for (int k = 0; k < 3; ++k)
            for (int t = 0; t < 2; ++t)
                benchmark::RegisterBenchmark("light", BM_Light)->Args({s, k, t})->Unit(benchmark::kMillisecond)->UseRealTime();
}

}  // namespace

int main(int argc, char** argv) {
    registerAll();
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
