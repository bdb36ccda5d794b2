// SoA vertex storage of the geometry layer (architecture: batches, not vertices).
#include "geometry/vertex.hpp"

namespace glshim::geometry {

void SoaBatch::reserve(std::size_t n) {
    for (auto* v : {&px, &py, &pz, &pw, &nx, &ny, &nz, &cr, &cg, &cb, &ca, &sr, &sg, &sb, &sa, &ts, &tt, &tr, &tq})
        v->reserve(n);
    edge.reserve(n);
}

void SoaBatch::clear() {
    for (auto* v : {&px, &py, &pz, &pw, &nx, &ny, &nz, &cr, &cg, &cb, &ca, &sr, &sg, &sb, &sa, &ts, &tt, &tr, &tq})
        v->clear();
    edge.clear();
}

void SoaBatch::push(const VertexIn& v) {
    px.push_back(v.position.x); py.push_back(v.position.y); pz.push_back(v.position.z); pw.push_back(v.position.w);
    nx.push_back(v.normal.x); ny.push_back(v.normal.y); nz.push_back(v.normal.z);
    cr.push_back(v.color.r); cg.push_back(v.color.g); cb.push_back(v.color.b); ca.push_back(v.color.a);
    sr.push_back(v.secondaryColor.r); sg.push_back(v.secondaryColor.g); sb.push_back(v.secondaryColor.b);
    sa.push_back(v.secondaryColor.a);
    ts.push_back(v.texCoord.s); tt.push_back(v.texCoord.t); tr.push_back(v.texCoord.p); tq.push_back(v.texCoord.q);
    edge.push_back(v.edgeFlag ? 1 : 0);
}

VertexIn SoaBatch::at(std::size_t i) const {
    VertexIn v;
    v.position = {px[i], py[i], pz[i], pw[i]};
    v.normal = {nx[i], ny[i], nz[i]};
    v.color = {cr[i], cg[i], cb[i], ca[i]};
    v.secondaryColor = {sr[i], sg[i], sb[i], sa[i]};
    v.texCoord = {ts[i], tt[i], tr[i], tq[i]};
    v.edgeFlag = edge[i] != 0;
    return v;
}

}  // namespace glshim::geometry
