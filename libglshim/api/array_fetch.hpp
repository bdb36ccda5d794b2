// Reading vertex arrays for a draw: resolution to memory, bounds, and the conversions of GL 2.1 §2.8 / Table 2.9.
#pragma once

#include <algorithm>
#include <cstddef>
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "api/common.hpp"
#include "backends/backend.hpp"
#include "geometry/vertex.hpp"
#include "api/display_lists.hpp"

namespace glshim::api {

inline constexpr std::uint64_t kUnlimitedElements = std::numeric_limits<std::uint64_t>::max();

// Bytes of one component of `type` (0 for a type no array accepts; a packed type's whole element).
std::size_t typeSize(GLenum type);
// A type whose element is one packed 32-bit word (GL 3.3 INT_2_10_10_10_REV and its unsigned form).
bool packedType(GLenum type);
// Component k of a packed 2_10_10_10 word (x, y, z: 10 bits; w: 2 bits), as a float; normalized
// signed values by the GL 4.2 rule max(c / (2^(b−1) − 1), −1).
float packedComponent(std::uint32_t word, int k, bool isSigned, bool normalized);
// The three unsigned floats of an UNSIGNED_INT_10F_11F_11F_REV word (GL 4.4 §10.3.8).
void unpack10f11f11f(std::uint32_t word, float out[3]);

// The driver's buffer objects mapped for reading during one draw (backends over a driver), let go
// of by release() (before the driver draws from them, GL 2.1 §2.9) or at destruction.
class BufferMaps {
public:
    explicit BufferMaps(backends::DriverPassthrough* driver) : driver_(driver) {}
    ~BufferMaps() { release(); }
    BufferMaps(const BufferMaps&) = delete;
    BufferMaps& operator=(const BufferMaps&) = delete;
    // Buffer `name`'s contents (nullptr: none, or *busy: the program has it mapped).
    const std::uint8_t* map(GLuint name, std::size_t* size, bool* busy);
    void release();
    bool holding() const { return !entries_.empty(); }

private:
    struct Entry {
        GLuint name;
        const std::uint8_t* data;
        std::size_t size;
        bool busy;
    };
    backends::DriverPassthrough* driver_;  // the driver holding the buffers (nullptr: none)
    std::vector<Entry> entries_;
};

// An enabled array resolved for one draw.
struct ResolvedArray {
    const std::uint8_t* base = nullptr;  // element 0
    std::size_t stride = 0;              // effective stride in bytes
    int size = 0;                        // components (4 for GL_BGRA)
    bool bgra = false;                   // size GL_BGRA: components stored as b, g, r, a (ARB_vertex_array_bgra)
    GLenum type = GL_FLOAT;
    // Elements that may be read: what fits in the buffer object for a buffer-backed array;
    // unlimited for client memory (glshim cannot know its extent).
    std::uint64_t count = kUnlimitedElements;
};

// The enabled arrays a draw reads: those whose attributes the geometry pipeline carries.
struct DrawSources {
    bool vertex = false;  // VERTEX_ARRAY enabled: vertices are generated
    unsigned attribs = 0;  // kAttr* bits (api/lists.hpp) of the enabled attribute arrays
    ResolvedArray position, normal, color, secondaryColor, texCoord, edgeFlag;
    std::uint64_t limit = kUnlimitedElements;  // indices below this are readable in every array
};

// Resolves the enabled arrays (on the forward backend, as the driver holds them: refreshArrays).
// Returns GL_NO_ERROR, or GL_INVALID_OPERATION when an array sources a mapped buffer object
// (GL 2.1 §2.9), a deleted one, or a NULL client pointer (a glshim guard). Buffer objects of a
// backend over a driver are mapped through `maps` (required there).
GLenum resolveSources(Context& c, DrawSources& out, BufferMaps* maps);

// The forward backend keeps the program's client arrays in the driver: glshim's copy of the ones
// that changed since (Context::client.staleArrays) is read back from it.
void refreshArrays(Context& c);

// Fills `out` with n vertices, element indices[i] (or first + i when indices is null) of the
// enabled arrays, converted as GL 2.1 §2.8 says; disabled arrays give the current values.
// Every element read must be below s.limit.
void gatherVertices(const Context& c, const DrawSources& s, const std::uint32_t* indices, std::uint64_t first,
                    std::size_t n, geometry::SoaBatch& out);

// As gatherVertices, for the pipeline alone: only enabled arrays are read into columns of
// `storage` (which may be longer than n); the other attributes are shared current values in the
// returned view, and nothing is filled per vertex for them.
// For the lighting evaluators alone (DirectDraw): without positionXyz, positions give only their
// w column (all 1 for arrays of fewer than 4 components), x, y and z null; with inPlace, packed
// float arrays (xyzw positions and RGBA colors at 16 bytes, xyz normals at 12) are read in place
// (Columns::stride 4 and 3); without texCoordAndEdge, texture coordinates and edge flags (which
// the driver reads from the program's arrays itself) are left as the current values.
struct EvaluatorInputs {
    bool positionXyz = true;
    bool inPlace = false;
    bool texCoordAndEdge = true;
};
geometry::SoaView gatherColumns(const Context& c, const DrawSources& s, const std::uint32_t* indices,
                                std::uint64_t first, std::size_t n, geometry::SoaBatch& storage,
                                EvaluatorInputs only = {});

// The extra attributes of an array draw (backends::ExtraAttributes): the program's texture
// coordinate arrays of units 1 …, its fog coordinate array and, where the driver may generate
// texture coordinates from them, its normals, each read at the element of a vertex's serial
// number: `first` + serial (DrawArrays), or elements[serial] (DrawElements).
class ArrayExtras final : public backends::ExtraAttributes {
public:
    // The enabled arrays among those (buffer objects mapped through `maps`, kept until the draw ends).
    void resolve(Context& c, BufferMaps* maps, bool normals);
    void fetch(unsigned bit, const std::uint32_t* serials, std::size_t n, float* out) const override;
    std::uint64_t first = 0;
    const std::uint32_t* elements = nullptr;

private:
    std::array<ResolvedArray, 9> arrays_{};  // fog coordinate, units 1 … 7, normal
};

// The carried attributes (fog coordinate, texture units 1 …) of vertices first … first + n − 1, or
// of elements[0 … n) when elements is not null, from the enabled arrays: what a display list
// keeps of a draw call beside its lit inputs.
void captureCarried(Context& c, BufferMaps* maps, std::uint64_t first, const std::uint32_t* elements, std::size_t n,
                    api::CarriedColumns& out);

// Bytes per index of an UNSIGNED_BYTE/SHORT/INT index type, or 0 for another type.
std::size_t indexSize(GLenum type);

// Reads `count` indices of `type` from `src` (any alignment); returns the largest (0 if none).
std::uint32_t readIndices(GLenum type, const void* src, std::size_t count, std::uint32_t* out);

// Replaces `indices` by positions into `unique`, the distinct values in ascending order, so a
// draw can fetch and light each referenced vertex once.
void compactIndices(std::vector<std::uint32_t>& indices, std::vector<std::uint32_t>& unique);

// Indices per part of a large indexed draw, live (drawElementRun) or from a list: each part's
// vertices are gathered and lit once, so what the draw needs beside its data is bounded.
inline constexpr std::size_t kIndexPart = std::size_t{1} << 18;

// Draws `count` indices of `mode` in parts of kIndexPart indices (live or from a list): `gather`
// takes a part's referenced vertices (their element values, distinct and ascending) and returns
// them as a view, lit once; the part's primitives follow its remapped indices. Carried
// attributes (`extras`, a backends::ExtraAttributes with a mask and an elements pointer) are
// fetched by serial when the assembly hands vertices on: serials run over the parts' vertices.
template <typename Extras, typename Gather>
void drawIndexParts(Context& c, GLenum mode, bool fromList, const std::uint32_t* indices, std::size_t count,
                    Extras& extras, Gather&& gather) {
    std::vector<std::uint32_t> part, referenced, serials;
    c.pipeline.begin(c, mode, fromList, extras.mask ? &extras : nullptr);
    for (std::size_t at = 0; at < count; at += kIndexPart) {
        const std::size_t m = std::min(kIndexPart, count - at);
        part.assign(indices + at, indices + at + m);
        compactIndices(part, referenced);
        geometry::SoaView v = gather(referenced);
        if (extras.mask) {
            v.serialBase = static_cast<std::uint32_t>(serials.size());
            serials.insert(serials.end(), referenced.begin(), referenced.end());
            extras.elements = serials.data();
        }
        c.pipeline.pushIndexed(c, v, part.data(), m);
    }
    c.pipeline.end(c);
}

}  // namespace glshim::api
