// One immediate-mode vertex into the pending batch, inline for the entry points (GL 2.1 §2.7: current values sampled).
#pragma once

#include "geometry/pipeline.hpp"
#include "state/context.hpp"

namespace glshim::geometry {

// NOTE: no FP arithmetic here (only copies), so a float glVertex needs no FP guard; the one
// place that computes, a full batch's lighting, takes it (flushFull).
inline void Pipeline::vertex(state::Context& c, const glm::vec4& position) {
    Pending& b = pending_;
    const std::size_t i = b.count;
    // The extra attributes of a sequence that writes one (texture units 1 …, fog coordinate) or
    // carries normals: each vertex keeps its own values (before startPending forgets the writes).
    if (const unsigned extra = (c.currentWritten & kExtraAttribs) | extras_.mask; extra && immediate_) [[unlikely]]
        extras_.vertex(c.current, c.currentWritten, sequenceFlushed_ + static_cast<std::uint32_t>(i));
    if (i == 0) {
        startPending(c);
    } else if (const unsigned fresh = c.currentWritten & ~b.perVertex) {
        addColumns(fresh);  // written since the first vertex: from now on per vertex
    }
    float* col = b.storage.data() + i;
    constexpr std::size_t K = kBatchVertices;
    col[(Pending::kPosition + 0) * K] = position.x;
    col[(Pending::kPosition + 1) * K] = position.y;
    col[(Pending::kPosition + 2) * K] = position.z;
    col[(Pending::kPosition + 3) * K] = position.w;
    const state::CurrentGroup& cur = c.current;
    col[(Pending::kNormal + 0) * K] = cur.normal.x;  // the normal always has a column (startPending)
    col[(Pending::kNormal + 1) * K] = cur.normal.y;
    col[(Pending::kNormal + 2) * K] = cur.normal.z;
    if (const unsigned per = b.perVertex & ~kAttrNormal) {
        auto store4 = [&](int base, const glm::vec4& v) {
            for (int k = 0; k < 4; ++k) col[static_cast<std::size_t>(base + k) * K] = v[k];
        };
        if (per & kAttrColor) store4(Pending::kColor, cur.color);
        if (per & kAttrSecondaryColor) store4(Pending::kSecondaryColor, cur.secondaryColor);
        if (per & kAttrTexCoord) store4(Pending::kTexCoord, cur.texCoord);
        if (per & kAttrEdgeFlag) b.edge[i] = cur.edgeFlag ? 1 : 0;
    }
    b.count = i + 1;
    stats.verticesSubmitted += 1;
    if (i + 1 == kBatchVertices) flushFull(c);
}

}  // namespace glshim::geometry
