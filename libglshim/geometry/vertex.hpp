// Vertices as the geometry layer carries them: submitted attributes, lit colors (GL 2.1 §2.6–2.7, §2.14).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace glshim::geometry {

// The attributes a vertex takes when it is specified (§2.7: current values are sampled).
struct VertexIn {
    glm::vec4 position{0, 0, 0, 1};
    glm::vec3 normal{0, 0, 1};
    glm::vec4 color{1, 1, 1, 1};
    glm::vec4 secondaryColor{0, 0, 0, 1};
    glm::vec4 texCoord{0, 0, 0, 1};
    bool edgeFlag = true;
};

// A vertex after lighting: both sides' colors; the face is chosen during assembly.
struct LitVertex {
    glm::vec4 position{0, 0, 0, 1};  // object space
    glm::vec4 frontPrimary{0}, frontSecondary{0}, backPrimary{0}, backSecondary{0};
    glm::vec4 texCoord{0, 0, 0, 1};
    bool edgeFlag = true;
};

// Structure-of-arrays storage of submitted vertices, lit in bulk.
struct SoaBatch {
    std::vector<float> px, py, pz, pw, nx, ny, nz, cr, cg, cb, ca, sr, sg, sb, sa, ts, tt, tr, tq;
    std::vector<std::uint8_t> edge;

    std::size_t size() const { return px.size(); }
    bool empty() const { return px.empty(); }
    void reserve(std::size_t n);
    void clear();
    void push(const VertexIn& v);
    VertexIn at(std::size_t i) const;
    bool operator==(const SoaBatch&) const = default;
};

}  // namespace glshim::geometry
