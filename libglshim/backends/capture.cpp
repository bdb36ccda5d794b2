// The capture backend: records lit primitive batches (issue: a backend interface tests can assert on).
#include "backends/capture.hpp"

namespace glshim::backends {

void CaptureBackend::drawPrimitives(const PrimitiveBatch& batch) {
    Draw d;
    d.batch.primitive = batch.primitive;
    d.batch.sourceMode = batch.sourceMode;
    d.batch.flat = batch.flat;
    d.batch.separateSpecular = batch.separateSpecular;
    d.batch.modelview = batch.modelview;
    d.batch.projection = batch.projection;
    const std::size_t n = batch.size();
    d.vertices.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const OutVertex v = batch.vertex(i);
        GlshimCapturedVertex& o = d.vertices[i];
        for (int k = 0; k < 4; ++k) {
            o.position[k] = v.position[k];
            o.color[k] = v.color[k];
            o.secondary_color[k] = v.secondaryColor[k];
            o.tex_coord[k] = v.texCoord[k];
        }
        o.edge_flag = v.edgeFlag ? 1 : 0;
    }
    draws.push_back(std::move(d));
}

}  // namespace glshim::backends
