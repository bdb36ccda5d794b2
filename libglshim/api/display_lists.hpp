// Display lists: recorded commands and geometry in batch form (GL 2.1 §5.4).
#pragma once

#include <GL/gl.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <vector>

#include "geometry/vertex.hpp"

namespace glshim::api {

struct Context;

inline constexpr int kMaxListNesting = 64;
// glGenLists hands out at most this many names at once (more: GL_OUT_OF_MEMORY).
inline constexpr int kMaxGenListsRange = 1 << 20;

// A process-wide unique id per geometry block (never reused, unlike addresses).
inline std::uint64_t nextGeometryBlockId() {
    static std::atomic<std::uint64_t> last{0};
    return ++last;
}

// The attributes a dereferenced draw call took from arrays glshim carries for the driver but never
// lights (fog coordinate, texture units 1 …): per vertex, in the order of the draw's vertices.
struct CarriedColumns {
    unsigned mask = 0;                          // geometry::kAttrFogCoord, unitTexCoordBit(u)
    std::array<std::vector<glm::vec4>, 8> slot;  // 0: fog coordinate (x), u: texture unit u
    static int slotOf(unsigned bit) {
        if (bit == geometry::kAttrFogCoord) return 0;
        for (unsigned u = 1; u < 8; ++u)
            if (bit == geometry::unitTexCoordBit(u)) return static_cast<int>(u);
        return -1;
    }
};

// A glBegin … glEnd sequence (or a dereferenced draw call) stored as one SoA batch.
struct GeometryBlock {
    std::uint64_t id = nextGeometryBlockId();  // tags its lit colors for reuse (Pipeline::beginReuse)
    GLenum mode = GL_POINTS;
    geometry::FrozenParts vertices;  // only the attribute groups each part set (freezePart)
    // Per vertex: the attributes the list set since the previous vertex or command (api::kAttr*);
    // the others keep whatever the current values are when the vertex is replayed.
    std::vector<std::uint8_t> explicitAttribs;
    // Attribute values set after the last vertex, and which (they still change the current values).
    geometry::VertexIn tail;
    std::uint8_t tailAttribs = 0;
    // Commands between Begin and End other than attributes and vertices (glMaterial, …), run
    // before the vertex with the given index.
    std::vector<std::pair<std::size_t, std::function<void(Context&)>>> markers;
    bool ended = true;  // false: the list ends inside its glBegin, leaving the primitive open
    // A draw call's arrays of the attributes glshim does not light (null: none).
    std::shared_ptr<const CarriedColumns> carriedColumns;
    const CarriedColumns& carried() const {
        static const CarriedColumns none;
        return carriedColumns ? *carriedColumns : none;
    }

    // Appends the vertices recorded since the last part (`recorded`, whose vertex i is the
    // block's vertex vertices.size() + i) as a part, keeping the groups they set. Throws
    // std::bad_alloc, changing nothing.
    void freezePart(const geometry::SoaBatch& recorded) {
        unsigned used = 0;
        for (std::size_t i = vertices.size(); i < explicitAttribs.size(); ++i) used |= explicitAttribs[i];
        vertices.append(geometry::FrozenBatch(recorded, used));
    }
    // Closes the recording: the last part, then what was reserved goes.
    void freeze(const geometry::SoaBatch& recorded) {
        if (!recorded.empty()) freezePart(recorded);
        explicitAttribs.shrink_to_fit();
        markers.shrink_to_fit();
    }
};

struct DisplayList {
    // Each element is a command replayed in order; geometry blocks replay in batch form.
    std::vector<std::function<void(Context&)>> commands;
    // The driver's own lists holding the runs of forwarded commands (api/lists.cpp), freed with it.
    std::vector<GLuint> driverLists;
    // The ids of its geometry blocks: their kept lit colors go when the list goes (api/lists.cpp).
    std::vector<std::uint64_t> blockIds;
    std::size_t vertices = 0;  // in its geometry blocks (how much a deletion gives back)
};

struct DisplayLists {
    std::map<GLuint, std::shared_ptr<const DisplayList>> lists;  // names in use (empty lists too)
    GLuint listBase = 0;

    // While compiling (glNewList … glEndList).
    GLuint compilingName = 0;
    GLenum compilingMode = 0;
    std::shared_ptr<DisplayList> compiling;
    std::unique_ptr<GeometryBlock> block;  // an open glBegin in the list being compiled
    geometry::SoaBatch blockVertices;      // … and its vertices so far
    bool blockOutOfMemory = false;         // a vertex of it could not be kept (GL_OUT_OF_MEMORY)
    geometry::VertexIn blockCurrent;       // attribute values the open block has set
    std::uint8_t blockAttribs = 0;         // attributes set since the last vertex or command

    int callDepth = 0;  // glCallList nesting during execution

    // The driver list the forwarded commands go into while compiling (0: none open), and driver
    // lists of deleted or replaced lists, freed once no list executes (callDepth 0).
    GLuint openDriverList = 0;
    std::vector<GLuint> driverListsToFree;
};

}  // namespace glshim::api
