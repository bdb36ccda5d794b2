// Geometry pipeline: batches of submitted vertices lit in bulk (GL 2.1 §2.14), then assembled (§2.6.1, §2.14.7).
#include "geometry/pipeline.hpp"

#include <algorithm>
#include <chrono>

#include "kernels/reference.hpp"
#include "kernels/simd.hpp"
#include "state/context.hpp"

namespace glshim::geometry {

namespace {

float clamp01(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }  // NaN → 0
glm::vec4 clamp01(const glm::vec4& v) { return {clamp01(v.x), clamp01(v.y), clamp01(v.z), clamp01(v.w)}; }

}  // namespace

AssemblyState Pipeline::assemblyState(const state::Context& c, GLenum mode, bool fromList) const {
    AssemblyState s;
    s.mode = mode;
    s.quadsAsInLists = fromList;
    s.flat = c.lighting.shadeModel == GL_FLAT;
    s.twoSided = c.lighting.lightingEnabled && c.lighting.twoSide;
    s.separateSpecular = c.lighting.lightingEnabled ? c.lighting.colorControl == GL_SEPARATE_SPECULAR_COLOR
                                                    : c.other.colorSumEnabled;
    s.frontFace = c.polygon.frontFace;
    s.modelview = c.modelview.top();
    s.projection = c.projection.top();
    s.viewport = c.viewport.viewport;
    return s;
}

void Pipeline::light(state::Context& c, const SoaBatch& in) {
    const std::size_t n = in.size();
    lit_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        LitVertex& v = lit_[i];
        v.position = {in.px[i], in.py[i], in.pz[i], in.pw[i]};
        v.texCoord = {in.ts[i], in.tt[i], in.tr[i], in.tq[i]};
        v.edgeFlag = in.edge[i] != 0;
    }
    if (!c.lighting.lightingEnabled) {
        // Lighting off: no lighting work, the vertex colors clamped (§2.14.6).
        for (std::size_t i = 0; i < n; ++i) {
            LitVertex& v = lit_[i];
            v.frontPrimary = v.backPrimary = clamp01(glm::vec4(in.cr[i], in.cg[i], in.cb[i], in.ca[i]));
            v.frontSecondary = v.backSecondary = clamp01(glm::vec4(in.sr[i], in.sg[i], in.sb[i], in.sa[i]));
        }
        return;
    }
    kernels::ReferenceInputs ri;
    ri.lighting = &c.lighting;
    ri.normalizeEnabled = c.transform.normalizeEnabled;
    ri.rescaleNormalEnabled = c.transform.rescaleNormalEnabled;
    ri.modelview = c.modelview.top();
    kernels::VertexBatch b;
    b.count = n;
    const std::vector<float>* pos[4] = {&in.px, &in.py, &in.pz, &in.pw};
    const std::vector<float>* nrm[3] = {&in.nx, &in.ny, &in.nz};
    const std::vector<float>* col[4] = {&in.cr, &in.cg, &in.cb, &in.ca};
    for (std::size_t k = 0; k < 4; ++k) b.position[k] = {pos[k]->data(), 1};
    for (std::size_t k = 0; k < 3; ++k) b.normal[k] = {nrm[k]->data(), 1};
    for (std::size_t k = 0; k < 4; ++k) b.color[k] = {col[k]->data(), 1};
    b.hasColor = true;
    // Only the colors assembly can use are computed: the back colors when two-sided, the
    // secondary when separate specular; the others are copies or the constant (0,0,0,1).
    const bool twoSided = c.lighting.twoSide;
    const bool separate = c.lighting.colorControl == GL_SEPARATE_SPECULAR_COLOR;
    out_.resize(16 * n);
    kernels::LitColors lc;
    for (std::size_t k = 0; k < 4; ++k) {
        lc.frontPrimary[k] = {out_.data() + (0 + k) * n, 1};
        lc.frontSecondary[k] = {separate ? out_.data() + (4 + k) * n : nullptr, 1};
        lc.backPrimary[k] = {twoSided ? out_.data() + (8 + k) * n : nullptr, 1};
        lc.backSecondary[k] = {twoSided && separate ? out_.data() + (12 + k) * n : nullptr, 1};
    }
    const auto t0 = std::chrono::steady_clock::now();
    // The SIMD kernel for every state it supports (derived once and cached across batches),
    // the scalar reference otherwise (architecture: kernels/).
    if (prepared_.prepare(ri, true, kernels::precisionFromEnvironment())) {
        prepared_.light(b, lc, n >= kernels::kParallelVertices ? threads() : 1);
        stats.kernelKeys.insert(prepared_.keyHash());
    } else {
        kernels::lightReference(ri, b, lc);
        stats.kernelKeys.insert(0);
    }
    stats.lightingSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    stats.verticesLit += n;
    stats.lightingBatches += 1;
    auto rgba = [&](std::size_t base, std::size_t i) {
        return glm::vec4(out_[(base + 0) * n + i], out_[(base + 1) * n + i], out_[(base + 2) * n + i],
                         out_[(base + 3) * n + i]);
    };
    const glm::vec4 noSecondary(0.0f, 0.0f, 0.0f, 1.0f);
    for (std::size_t i = 0; i < n; ++i) {
        LitVertex& v = lit_[i];
        v.frontPrimary = rgba(0, i);
        v.frontSecondary = separate ? rgba(4, i) : noSecondary;
        v.backPrimary = twoSided ? rgba(8, i) : v.frontPrimary;
        v.backSecondary = twoSided ? (separate ? rgba(12, i) : noSecondary) : v.frontSecondary;
    }
}

unsigned Pipeline::threads() {
    if (threads_ == 0) threads_ = kernels::threadsFromEnvironment();
    return threads_;
}

void Pipeline::begin(state::Context& c, GLenum mode, bool fromList) {
    active_ = true;
    if (c.backendImpl && c.backendImpl->forwards()) c.backendImpl->sync(state::driverSync(c, false));
    pending_.clear();
    assembler_.begin(assemblyState(c, mode, fromList), c.backendImpl.get());
    primitivesAtBegin_ = assembler_.primitivesEmitted();
    stats.draws += 1;
}

void Pipeline::vertex(state::Context& c, const VertexIn& v) {
    pending_.push(v);
    stats.verticesSubmitted += 1;
    if (pending_.size() >= kBatchVertices) flushLighting(c);
}

void Pipeline::flushLighting(state::Context& c) {
    if (pending_.empty()) return;
    light(c, pending_);
    for (const LitVertex& v : lit_) assembler_.push(v);
    pending_.clear();
}

void Pipeline::end(state::Context& c) {
    flushLighting(c);
    assembler_.end();
    stats.primitives += assembler_.primitivesEmitted() - primitivesAtBegin_;
    active_ = false;
}

void Pipeline::drawBatch(state::Context& c, GLenum mode, const SoaBatch& vertices) {
    begin(c, mode);
    // Light in chunks so long sequences stay in bounded memory.
    SoaBatch chunk;
    chunk.reserve(kBatchVertices);
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        chunk.push(vertices.at(i));
        if (chunk.size() == kBatchVertices || i + 1 == vertices.size()) {
            light(c, chunk);
            for (const LitVertex& v : lit_) assembler_.push(v);
            chunk.clear();
        }
    }
    stats.verticesSubmitted += vertices.size();
    end(c);
}

void Pipeline::drawIndexed(state::Context& c, GLenum mode, const SoaBatch& unique, const std::uint32_t* indices,
                           std::size_t count, bool fromList) {
    light(c, unique);  // each referenced vertex once
    std::vector<LitVertex> lit = std::move(lit_);
    begin(c, mode, fromList);
    for (std::size_t i = 0; i < count; ++i) assembler_.push(lit[indices[i]]);
    stats.verticesSubmitted += count;
    lit_ = std::move(lit);
    end(c);
}

}  // namespace glshim::geometry

namespace glshim::state {

backends::DriverSync driverSync(const Context& c, bool litColor) {
    backends::DriverSync s;
    s.modelview = c.modelview.top();
    s.projection = c.projection.top();
    s.texture = c.texture.top();
    s.viewport = c.viewport.viewport;
    s.depthRange = c.viewport.depthRange;
    s.frontFace = c.polygon.frontFace;
    s.color = c.current.color;
    s.secondaryColor = c.current.secondaryColor;
    if (litColor && c.lighting.lightingEnabled) {
        // NOTE: the raster position is lit like a vertex (§2.13); glshim lights it at the
        // object-space origin with the current normal, since the position is the driver's.
        kernels::ReferenceInputs ri;
        ri.lighting = &c.lighting;
        ri.normalizeEnabled = c.transform.normalizeEnabled;
        ri.rescaleNormalEnabled = c.transform.rescaleNormalEnabled;
        ri.modelview = c.modelview.top();
        ri.currentColor = c.current.color;
        const float pos[4] = {0, 0, 0, 1};
        const float* n = &c.current.normal[0];
        float pri[4], sec[4];
        kernels::lightReference(ri, kernels::VertexBatch::packed(1, pos, n, nullptr),
                                kernels::LitColors::packed(pri, sec, nullptr, nullptr));
        s.color = {pri[0], pri[1], pri[2], pri[3]};
        s.secondaryColor = {sec[0], sec[1], sec[2], sec[3]};
    }
    return s;
}

}  // namespace glshim::state
