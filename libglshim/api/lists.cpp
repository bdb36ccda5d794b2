// Display lists: glGenLists … glCallLists and the recording hooks, GL 2.1 §5.4 (commands compiled
// in order, errors raised at execution, geometry kept in batch form).
#include "api/lists.hpp"

#include <algorithm>
#include <cstring>
#include <malloc.h>
#include <new>

#include "api/array_fetch.hpp"
#include "api/passthrough.hpp"
#include "backends/backend.hpp"
#include "backends/forward/passthrough.hpp"
#include "api/display_lists.hpp"

namespace glshim::api {
namespace {


api::DisplayLists& L(Context& c) { return c.lists; }
void freeDriverLists(Context& c);

// Applies the attributes in `mask` of v to the current values, as the glNormal/glColor/… calls
// the list recorded would.
void applyAttribs(Context& c, const geometry::VertexIn& v, unsigned mask) {
    if (mask & kAttrNormal) c.writeNormal(v.normal);
    if (mask & kAttrColor) setCurrentColor(c, v.color);
    if (mask & kAttrSecondaryColor) c.writeSecondaryColor(v.secondaryColor);
    if (mask & kAttrTexCoord) c.writeTexCoord(v.texCoord);
    if (mask & kAttrEdgeFlag) c.writeEdgeFlag(v.edgeFlag);
}

// The extra attributes of a recorded block's vertices, by serial number (its vertex index): the
// normals the list kept (for the driver's texture coordinate generation) and the carried arrays
// of a dereferenced draw call.
class BlockExtras final : public backends::ExtraAttributes {
public:
    BlockExtras(const geometry::FrozenBatch& vertices, const api::CarriedColumns& carried, bool normals)
        : single_(&vertices), carried_(carried) {
        mask = carried.mask | (normals ? kAttrNormal : 0u);
    }
    BlockExtras(const geometry::FrozenParts& vertices, const api::CarriedColumns& carried, bool normals)
        : parts_(&vertices), carried_(carried) {
        mask = carried.mask | (normals ? kAttrNormal : 0u);
    }
    // Serial s names vertex elements[s] of the block (null: vertex s).
    const std::uint32_t* elements = nullptr;

    void fetch(unsigned bit, const std::uint32_t* serials, std::size_t n, float* out) const override {
        auto vertexOf = [this](std::uint32_t s) { return elements ? std::size_t{elements[s]} : std::size_t{s}; };
        if (bit == kAttrNormal) {
            for (std::size_t i = 0; i < n; ++i) {
                const std::size_t s = vertexOf(serials[i]);
                const glm::vec3 nv = single_ ? single_->at(s).normal : parts_->at(s).normal;
                out[4 * i] = nv.x;
                out[4 * i + 1] = nv.y;
                out[4 * i + 2] = nv.z;
                out[4 * i + 3] = 0.0f;
            }
            return;
        }
        const int slot = api::CarriedColumns::slotOf(bit);
        if (slot < 0) return;
        const std::vector<glm::vec4>& v = carried_.slot[static_cast<std::size_t>(slot)];
        for (std::size_t i = 0; i < n; ++i)
            for (int k = 0; k < 4; ++k) out[4 * i + static_cast<std::size_t>(k)] = v[vertexOf(serials[i])][k];
    }

private:
    const geometry::FrozenBatch* single_ = nullptr;
    const geometry::FrozenParts* parts_ = nullptr;
    const api::CarriedColumns& carried_;
};

// The carried attributes of vertex i, to the driver's immediate mode (a block glshim passes through).
void passCarried(const api::CarriedColumns& carried, std::size_t i) {
    for (unsigned bits = carried.mask; bits != 0; bits &= bits - 1) {
        const unsigned bit = bits & (~bits + 1u);
        const int slot = api::CarriedColumns::slotOf(bit);
        if (slot < 0) continue;
        const glm::vec4& v = carried.slot[static_cast<std::size_t>(slot)][i];
        if (slot == 0) forward::driverFogCoord(v.x);
        else forward::driverMultiTexCoord(static_cast<GLuint>(slot), v);
    }
}

// Executes a recorded Begin … End: vertices go to the pipeline in bulk, attributes the list set
// take effect vertex by vertex, the rest are the current values now.
void replayBlock(Context& c, const GeometryBlock& b) {
    const bool begins = !c.insideBeginEnd;
    const bool through = begins && passThrough(c);
    // A whole block (no glMaterial or other command inside, closed by its own glEnd) lights the
    // same way every time its inputs are the same: the pipeline may reuse its lit colors.
    const bool reusable = begins && !through && b.markers.empty() && b.ended;
    const std::size_t n = b.vertices.size();
    const unsigned mask = b.explicitAttribs.empty() ? 0u : b.explicitAttribs[0];
    const bool bulk = reusable && n > 0 &&
        std::all_of(b.explicitAttribs.begin(), b.explicitAttribs.end(), [mask](std::uint8_t a) { return a == mask; });
    // In bulk the pipeline asks the block itself for the vertices' extra attributes; one by one,
    // the pipeline keeps them from the current values.
    const BlockExtras extras(b.vertices, b.carried(), c.texgenUsed && (mask & kAttrNormal));
    if (!begins) {
        c.setError(GL_INVALID_OPERATION);  // the recorded glBegin fails; its vertices join the open one
    } else if (through) {
        beginPassthrough(c, b.mode);  // the driver's own immediate mode takes the block
    } else {
        c.insideBeginEnd = true;
        c.beginMode = b.mode;
    }
    // Out of memory before the block's glEnd, its primitive is closed all the same (unless the
    // list leaves it open by design), and the pipeline is idle.
    struct CloseOnThrow {
        Context& c;
        bool armed;
        ~CloseOnThrow() {
            if (!armed) return;
            c.pipeline.abandon();
            c.insideBeginEnd = false;
        }
    } closeOnThrow{c, begins && !through && b.ended};
    if (begins && !through) {
        if (bulk) c.pipeline.begin(c, b.mode, true, extras.mask ? &extras : nullptr);
        else c.pipeline.beginImmediate(c, b.mode, true, c.texgenUsed);
    }
    if (reusable) {
        // The current normal and color matter only if the first vertex does not set them (later
        // vertices inherit what the block set before them).
        const unsigned first = b.explicitAttribs.empty() ? 0u : b.explicitAttribs[0];
        c.pipeline.beginReuse(b.id, (first & kAttrNormal) ? nullptr : &c.current.normal,
                              (first & kAttrColor) ? nullptr : &c.current.color);
    }
    std::size_t m = 0;
    if (bulk) {
        // Every vertex sets the same attributes, so the others keep their current values through
        // the block: the block's columns go to the pipeline in bulk, as a draw call's would, and
        // the current values end as the last vertex (and the attributes after it) left them.
        std::uint32_t serial = 0;  // the block's vertex numbers run on across its parts
        for (const geometry::FrozenBatch& part : b.vertices.parts()) {
            geometry::SoaView v = geometry::SoaView::of(part);
            v.serialBase = serial;
            serial += static_cast<std::uint32_t>(part.size());
            if (!(mask & kAttrNormal)) v.normal = geometry::Columns<3>{{}, c.current.normal};
            if (!(mask & kAttrColor)) v.color = geometry::Columns<4>{{}, c.current.color};
            if (!(mask & kAttrSecondaryColor)) v.secondaryColor = geometry::Columns<4>{{}, c.current.secondaryColor};
            if (!(mask & kAttrTexCoord)) v.texCoord = geometry::Columns<4>{{}, c.current.texCoord};
            if (!(mask & kAttrEdgeFlag)) {
                v.edge = nullptr;
                v.edgeValue = c.current.edgeFlag;
            }
            c.pipeline.submit(c, v);
        }
        applyAttribs(c, b.vertices.at(n - 1), mask);
    }
    for (std::size_t i = bulk ? n : 0; i < n; ++i) {
        for (; m < b.markers.size() && b.markers[m].first == i; ++m) b.markers[m].second(c);
        const geometry::VertexIn v = b.vertices.at(i);
        applyAttribs(c, v, b.explicitAttribs[i]);
        if (c.passthroughBegin && b.carried().mask) {
            flushPassthroughAttributes(c);
            passCarried(b.carried(), i);
        }
        if (c.insideBeginEnd) submitVertex(c, v.position);
    }
    for (; m < b.markers.size(); ++m) b.markers[m].second(c);
    applyAttribs(c, b.tail, b.tailAttribs);
    if (!b.ended) return;  // the primitive stays open for what follows the list
    if (c.insideBeginEnd && c.passthroughBegin) {
        endPassthrough(c);
    } else if (c.insideBeginEnd) {
        c.pipeline.end(c);
        c.pipeline.endReuse();
        c.insideBeginEnd = false;
    } else {
        c.setError(GL_INVALID_OPERATION);  // a marker ended it: the recorded glEnd fails
    }
    closeOnThrow.armed = false;
}

void callList(Context& c, GLuint name) {
    auto& lists = L(c);
    if (lists.callDepth >= api::kMaxListNesting) return;  // deeper calls are ignored (GL 2.1 §5.4)
    const auto it = lists.lists.find(name);
    if (it == lists.lists.end()) return;
    const std::shared_ptr<const DisplayList> keep = it->second;  // survives glDeleteLists in itself
    // NOTE: commands replayed here are not recorded again (glCallList under
    // GL_COMPILE_AND_EXECUTE records only the call).
    // NOTE: a command that runs out of memory is GL_OUT_OF_MEMORY, and the list goes on with the
    // next one (a block closes its primitive first: replayBlock).
    ++lists.callDepth;
    for (const auto& cmd : keep->commands) withoutThrowing(c, [&] { cmd(c); });
    --lists.callDepth;
    freeDriverLists(c);
}

// Offset of list i of a glCallLists array of `type`, or false for an invalid type.
bool listOffset(GLenum type, const void* data, GLsizei i, GLuint* out) {
    const auto* b = static_cast<const GLubyte*>(data);
    switch (type) {
        case GL_BYTE: *out = static_cast<GLuint>(static_cast<const GLbyte*>(data)[i]); return true;
        case GL_UNSIGNED_BYTE: *out = b[i]; return true;
        case GL_SHORT: *out = static_cast<GLuint>(static_cast<const GLshort*>(data)[i]); return true;
        case GL_UNSIGNED_SHORT: *out = static_cast<const GLushort*>(data)[i]; return true;
        case GL_INT: *out = static_cast<GLuint>(static_cast<const GLint*>(data)[i]); return true;
        case GL_UNSIGNED_INT: *out = static_cast<const GLuint*>(data)[i]; return true;
        case GL_FLOAT: {
            // NOTE: toward zero as a GLint; NaN gives 0 and out-of-range values saturate (a float
            // cast outside the int range is undefined behaviour in C++).
            GLfloat f;
            std::memcpy(&f, static_cast<const GLfloat*>(data) + i, sizeof f);
            const GLint v = std::isnan(f) ? 0 : f >= 2147483648.0f ? 2147483647 : f < -2147483648.0f ? (-2147483647 - 1)
                                                                                                       : static_cast<GLint>(f);
            *out = static_cast<GLuint>(v);
            return true;
        }
        case GL_2_BYTES: *out = static_cast<GLuint>(b[2 * i] << 8 | b[2 * i + 1]); return true;
        case GL_3_BYTES: *out = static_cast<GLuint>(b[3 * i] << 16 | b[3 * i + 1] << 8 | b[3 * i + 2]); return true;
        case GL_4_BYTES:
            *out = static_cast<GLuint>(b[4 * i]) << 24 | static_cast<GLuint>(b[4 * i + 1]) << 16 |
                   static_cast<GLuint>(b[4 * i + 2]) << 8 | b[4 * i + 3];
            return true;
        default: return false;
    }
}

bool validCallListsType(GLenum type) {
    GLuint dummy = 0;
    const GLubyte zeros[4] = {0, 0, 0, 0};
    return listOffset(type, zeros, 0, &dummy);
}

std::size_t callListsElementSize(GLenum type) {
    switch (type) {
        case GL_BYTE:
        case GL_UNSIGNED_BYTE: return 1;
        case GL_SHORT:
        case GL_UNSIGNED_SHORT:
        case GL_2_BYTES: return 2;
        case GL_3_BYTES: return 3;
        default: return 4;
    }
}

void callLists(Context& c, GLsizei n, GLenum type, const void* data) {
    for (GLsizei i = 0; i < n; ++i) {
        GLuint offset = 0;
        listOffset(type, data, i, &offset);
        callList(c, L(c).listBase + offset);
    }
}

// Frees the driver lists of deleted and replaced lists once no list executes.
void freeDriverLists(Context& c) {
    auto& lists = L(c);
    if (lists.callDepth != 0 || lists.driverListsToFree.empty()) return;
    if (c.driver())
        for (GLuint name : lists.driverListsToFree) c.driver()->deleteDriverList(name);
    lists.driverListsToFree.clear();
}

// A list that goes away (deleted, or replaced by glEndList): its driver lists are freed with it.
// The lit colors kept for its blocks go at once (in this context; another context sharing the
// list evicts them as least recently used, and block ids are never reused).
void dropList(Context& c, const std::shared_ptr<const DisplayList>& list) {
    if (!list) return;
    for (const std::uint64_t id : list->blockIds) c.pipeline.forgetLit(id);
    if (list->driverLists.empty()) return;
    auto& pending = L(c).driverListsToFree;
    try {
        pending.insert(pending.end(), list->driverLists.begin(), list->driverLists.end());
    } catch (const std::bad_alloc&) {
        // No room to defer: freed now unless a list is running (then the driver keeps them).
        if (c.driver() && L(c).callDepth == 0)
            for (GLuint name : list->driverLists) c.driver()->deleteDriverList(name);
    }
}

// NOTE: after a deletion of many lists or of many vertices, the allocator hands its free pages
// back to the system (glibc keeps small freed blocks in its arenas otherwise): a program that
// deletes its lists gets the memory back, as it would from Mesa.
void giveBackMemory(std::size_t lists, std::size_t vertices) {
#ifdef __GLIBC__
    if (lists >= 1024 || vertices >= (std::size_t{1} << 16)) malloc_trim(0);
#else
    (void)lists;
    (void)vertices;
#endif
}

// The driver list of one run of forwarded commands, executed in its place in the list.
void replayDriverList(Context& c, GLuint name) {
    backends::Backend* b = c.backendImpl.get();
    if (!c.driver()) return;
    if (c.passthroughBegin) {
        // NOTE: the driver is between glBegin and glEnd: no state command may reach it; the
        // vertex attributes set so far go first, in order.
        flushPassthroughAttributes(c);
    } else {
        const support::NonStopFloatingPoint nonStop;  // the sync may light (a raster position in the list)
        b->sync(geometry::driverSync(c));
    }
    c.driver()->callDriverList(name);
    shaderStateChanged(c);  // the list may bind a program
}

}  // namespace

void openDriverSegment(Context& c) {
    auto& lists = L(c);
    if (!compiling(c) || lists.openDriverList != 0 || !c.driver()) return;
    if (lists.compilingMode == GL_COMPILE_AND_EXECUTE) {
        const support::NonStopFloatingPoint nonStop;
        c.backendImpl->sync(geometry::driverSync(c));  // the forwarded commands also execute now
    }
    const GLuint name = c.driver()->newDriverList(lists.compilingMode);
    if (name == 0) return;
    recordCommand(c, [name](Context& cc) { replayDriverList(cc, name); });
    lists.compiling->driverLists.push_back(name);
    lists.openDriverList = name;
}

void closeDriverSegment(Context& c) {
    auto& lists = L(c);
    if (lists.openDriverList == 0) return;
    lists.openDriverList = 0;
    if (c.driver()) c.driver()->endDriverList();
}

namespace {
void keepCommand(Context& c, std::function<void(Context&)> replay) {
    auto& lists = L(c);
    closeDriverSegment(c);
    if (lists.block) {
        // Attributes set before this command take effect before it, in order.
        GeometryBlock& b = *lists.block;
        if (b.markers.capacity() - b.markers.size() < 2) b.markers.reserve(2 * b.markers.size() + 2);  // both or neither
        if (lists.blockAttribs) {
            const geometry::VertexIn values = lists.blockCurrent;
            const unsigned mask = lists.blockAttribs;
            b.markers.emplace_back(b.vertices.size() + lists.blockVertices.size(), [values, mask](Context& cc) { applyAttribs(cc, values, mask); });
            lists.blockAttribs = 0;
            b.tailAttribs = 0;
        }
        b.markers.emplace_back(b.vertices.size() + lists.blockVertices.size(), std::move(replay));
    } else
        lists.compiling->commands.push_back(std::move(replay));
}
}  // namespace

// NOTE: a command the list cannot keep for want of memory is GL_OUT_OF_MEMORY and missing from
// the list (under GL_COMPILE_AND_EXECUTE it still executes); nothing else changes.
bool recordCommand(Context& c, std::function<void(Context&)> replay) {
    auto& lists = L(c);
    if (!compiling(c)) return false;
    withoutThrowing(c, [&] { keepCommand(c, std::move(replay)); });
    return lists.compilingMode == GL_COMPILE;
}

bool recordGeometry(Context& c, GLenum mode, std::size_t count, const GatherPart& gather, unsigned explicitAttribs,
                    api::CarriedColumns carried) {
    auto& lists = L(c);
    if (!compiling(c)) return false;
    closeDriverSegment(c);
    if (lists.block) {
        // A draw call between Begin and End fails when the list runs.
        return recordCommand(c, [](Context& cc) { cc.setError(GL_INVALID_OPERATION); });
    }
    auto block = std::make_shared<GeometryBlock>();
    block->mode = mode;
    geometry::SoaBatch part;
    for (std::size_t at = 0; at < count; at += geometry::FrozenParts::kPart) {
        const std::size_t m = std::min(geometry::FrozenParts::kPart, count - at);
        gather(at, m, part);
        block->vertices.append(geometry::FrozenBatch(part, explicitAttribs, 0, m));
    }
    block->explicitAttribs.assign(count, static_cast<std::uint8_t>(explicitAttribs));
    if (carried.mask) block->carriedColumns = std::make_shared<const api::CarriedColumns>(std::move(carried));
    lists.compiling->blockIds.push_back(block->id);
    lists.compiling->vertices += block->vertices.size();
    lists.compiling->commands.push_back([block](Context& cc) {
        // A draw call fails between Begin and End (GL 2.1 §2.6.3) and draws nothing.
        if (cc.insideBeginEnd) return cc.setError(GL_INVALID_OPERATION);
        replayBlock(cc, *block);
    });
    return lists.compilingMode == GL_COMPILE;
}

bool recordIndexedGeometry(Context& c, GLenum mode, std::size_t unique, const GatherPart& gather,
                           const std::vector<std::uint32_t>& indices, unsigned explicitAttribs,
                           api::CarriedColumns carried) {
    auto& lists = L(c);
    if (!compiling(c)) return false;
    closeDriverSegment(c);
    if (lists.block) return recordCommand(c, [](Context& cc) { cc.setError(GL_INVALID_OPERATION); });
    struct Indexed {
        GLenum mode;
        geometry::FrozenBatch unique;
        std::vector<std::uint32_t> indices;
        unsigned attribs;
        api::CarriedColumns carried;
    };
    geometry::FrozenBatch vertices(unique, explicitAttribs);
    {
        geometry::SoaBatch gathered;
        for (std::size_t at = 0; at < unique; at += geometry::FrozenParts::kPart) {
            const std::size_t m = std::min(geometry::FrozenParts::kPart, unique - at);
            gather(at, m, gathered);
            vertices.fill(gathered, at);
        }
    }
    auto rec = std::make_shared<const Indexed>(Indexed{mode, std::move(vertices), indices, explicitAttribs, std::move(carried)});
    lists.compiling->vertices += unique + indices.size();
    lists.compiling->commands.push_back([rec](Context& cc) {
        if (cc.insideBeginEnd) return cc.setError(GL_INVALID_OPERATION);
        if (rec->indices.empty()) return;
        if (passThrough(cc)) {
            // The driver's immediate mode takes the recorded array elements, in order.
            beginPassthrough(cc, rec->mode);
            for (const std::uint32_t i : rec->indices) {
                const geometry::VertexIn v = rec->unique.at(i);
                applyAttribs(cc, v, rec->attribs);
                if (rec->carried.mask) {
                    flushPassthroughAttributes(cc);
                    passCarried(rec->carried, i);
                }
                passthroughVertex(cc, v.position);
            }
            return endPassthrough(cc);
        }
        // Attributes the draw did not take from arrays are the current values now.
        // The recorded columns in place; what the recording did not set, the current values now.
        geometry::SoaView batch = geometry::SoaView::of(rec->unique);
        const unsigned inherited = ~rec->attribs;
        if (inherited & kAttrNormal) batch.normal = geometry::Columns<3>{{}, cc.current.normal};
        if (inherited & kAttrColor) batch.color = geometry::Columns<4>{{}, cc.current.color};
        if (inherited & kAttrSecondaryColor) batch.secondaryColor = geometry::Columns<4>{{}, cc.current.secondaryColor};
        if (inherited & kAttrTexCoord) batch.texCoord = geometry::Columns<4>{{}, cc.current.texCoord};
        if (inherited & kAttrEdgeFlag) {
            batch.edge = nullptr;
            batch.edgeValue = cc.current.edgeFlag;
        }
        BlockExtras extras(rec->unique, rec->carried, cc.texgenUsed && (rec->attribs & kAttrNormal));
        if (rec->indices.size() <= kIndexPart) {
            cc.pipeline.drawIndexed(cc, rec->mode, batch, rec->indices.data(), rec->indices.size(), true,
                                    extras.mask ? &extras : nullptr);
        } else {
            // A large draw goes in parts of kIndexPart indices, as outside a list: each part's
            // vertices gathered from the list's and lit once, so the replay needs the part
            // beside the list.
            geometry::SoaBatch scratch;
            drawIndexParts(cc, rec->mode, true, rec->indices.data(), rec->indices.size(), extras,
                           [&](const std::vector<std::uint32_t>& referenced) {
                               return geometry::gatherView(batch, referenced.data(), referenced.size(), scratch);
                           });
        }
        // As the recorded sequence of array elements would leave them (the last vertex's values).
        applyAttribs(cc, rec->unique.at(rec->indices.back()), rec->attribs);
    });
    return lists.compilingMode == GL_COMPILE;
}

namespace {
// The open block into the list being compiled, in its compact form. The block is closed whatever
// happens; std::bad_alloc (from here) leaves it out of the list.
void closeBlock(Context& c) {
    auto& lists = L(c);
    std::unique_ptr<GeometryBlock> open = std::move(lists.block);
    const geometry::SoaBatch recorded = std::move(lists.blockVertices);
    lists.blockVertices = geometry::SoaBatch{};  // a large block's storage goes with `recorded`
    open->freeze(recorded);
    std::shared_ptr<const GeometryBlock> block(std::move(open));
    lists.compiling->blockIds.push_back(block->id);
    lists.compiling->commands.push_back([block](Context& cc) { replayBlock(cc, *block); });
    lists.compiling->vertices += block->vertices.size();
}
}  // namespace

bool recordBegin(Context& c, GLenum mode) {
    auto& lists = L(c);
    if (!compiling(c)) return false;
    closeDriverSegment(c);
    if (lists.block || mode > GL_POLYGON) {
        // Fails at execution (nested Begin, bad mode): keep it as a plain command.
        return recordCommand(c, [mode](Context&) { glBegin(mode); });
    }
    // Out of memory, the block is not opened: its vertices and glEnd are kept as commands.
    withoutThrowing(c, [&] {
        lists.block = std::make_unique<GeometryBlock>();
        lists.blockVertices = geometry::SoaBatch{};
        lists.blockOutOfMemory = false;
        lists.block->mode = mode;
        lists.blockAttribs = 0;
    });
    return lists.compilingMode == GL_COMPILE;
}

bool recordEnd(Context& c) {
    auto& lists = L(c);
    if (!compiling(c)) return false;
    closeDriverSegment(c);
    if (!lists.block) return recordCommand(c, [](Context&) { glEnd(); });
    withoutThrowing(c, [&] { closeBlock(c); });
    return lists.compilingMode == GL_COMPILE;
}

bool recordAttribCompiling(Context& c, unsigned bit, const geometry::VertexIn& value,
                           std::function<void(Context&)> replay) {
    auto& lists = L(c);
    if (!compiling(c)) return false;
    closeDriverSegment(c);
    if (!lists.block) return recordCommand(c, std::move(replay));
    geometry::VertexIn& cur = lists.blockCurrent;
    if (bit & kAttrNormal) cur.normal = value.normal;
    if (bit & kAttrColor) cur.color = value.color;
    if (bit & kAttrSecondaryColor) cur.secondaryColor = value.secondaryColor;
    if (bit & kAttrTexCoord) cur.texCoord = value.texCoord;
    if (bit & kAttrEdgeFlag) cur.edgeFlag = value.edgeFlag;
    lists.blockAttribs = static_cast<std::uint8_t>(lists.blockAttribs | bit);
    lists.block->tail = cur;
    lists.block->tailAttribs = lists.blockAttribs;
    return lists.compilingMode == GL_COMPILE;
}

bool recordVertexCompiling(Context& c, const glm::vec4& position, std::function<void(Context&)> replay) {
    auto& lists = L(c);
    if (!compiling(c)) return false;
    closeDriverSegment(c);
    if (!lists.block) return recordCommand(c, std::move(replay));  // a vertex outside Begin in this list
    geometry::VertexIn v = lists.blockCurrent;
    v.position = position;
    // Once a vertex could not be kept, the rest of the block is dropped without trying again.
    if (lists.blockOutOfMemory) return lists.compilingMode == GL_COMPILE;
    // Both or neither (SoaBatch::push changes nothing when it throws).
    const bool kept = withoutThrowing(c, [&] {
        lists.block->explicitAttribs.push_back(lists.blockAttribs);
        try {
            lists.blockVertices.push(v);
        } catch (...) {
            lists.block->explicitAttribs.pop_back();
            throw;
        }
    });
    if (!kept) {
        lists.blockOutOfMemory = true;
        return lists.compilingMode == GL_COMPILE;
    }
    // A full part goes to its compact form now: recording holds at most one part uncompacted.
    if (lists.blockVertices.size() == geometry::FrozenParts::kPart) {
        if (withoutThrowing(c, [&] { lists.block->freezePart(lists.blockVertices); })) lists.blockVertices.clear();
        else lists.blockOutOfMemory = true;
    }
    lists.blockAttribs = 0;  // attributes after this vertex start afresh
    lists.block->tailAttribs = 0;
    return lists.compilingMode == GL_COMPILE;
}

}  // namespace glshim::api

using namespace glshim::api;

GLSHIM_EXPORT GLuint glGenLists(GLsizei range) {
    GLSHIM_ENTRY(glGenLists, range);
    Context* c = ctxOutsideBeginEnd();
    if (!c) return 0;
    if (range < 0) {
        c->setError(GL_INVALID_VALUE);
        return 0;
    }
    if (range == 0) return 0;
    // NOTE: an implementation limit (GL_OUT_OF_MEMORY, GL 2.1 §2.5): every name costs a map node.
    if (range > glshim::api::kMaxGenListsRange) {
        c->setError(GL_OUT_OF_MEMORY);
        return 0;
    }
    auto& lists = c->lists.lists;
    // NOTE: names after the largest in use (as Mesa hands them out): one lookup, so a program's
    // glGenLists(1) loop costs what it allocates. Only when the names above it run out are the
    // gaps between used names scanned for a run of `range`.
    const GLuint want = static_cast<GLuint>(range);
    const GLuint top = lists.empty() ? 0u : lists.rbegin()->first;
    GLuint candidate = 0;
    if (0xFFFFFFFFu - top >= want) {
        candidate = top + 1;
    } else {
        GLuint from = 1;
        for (const auto& [name, list] : lists) {
            if (name - from >= want) break;  // [from, name) is free and long enough
            from = name + 1;
        }
        if (from != 0 && 0xFFFFFFFFu - from >= want - 1) candidate = from;
    }
    if (candidate == 0) {
        c->setError(GL_OUT_OF_MEMORY);
        return 0;
    }
    // The names start as empty lists, all sharing one (glEndList replaces the pointer).
    static const std::shared_ptr<const DisplayList> empty = std::make_shared<DisplayList>();
    try {
        for (GLuint k = 0; k < static_cast<GLuint>(range); ++k) lists[candidate + k] = empty;
    } catch (const std::bad_alloc&) {
        for (GLuint k = 0; k < static_cast<GLuint>(range); ++k) lists.erase(candidate + k);
        c->setError(GL_OUT_OF_MEMORY);
        return 0;
    }
    return candidate;
}

GLSHIM_EXPORT void glNewList(GLuint list, GLenum mode) {
    GLSHIM_ENTRY(glNewList, list, mode);
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) return c->setError(GL_INVALID_ENUM);
    if (list == 0) return c->setError(GL_INVALID_VALUE);
    if (c->lists.compiling) return c->setError(GL_INVALID_OPERATION);
    // Out of memory, no list is compiled: the commands that follow execute (GL_OUT_OF_MEMORY).
    if (!withoutThrowing(*c, [&] { c->lists.compiling = std::make_shared<DisplayList>(); })) return;
    c->lists.compilingName = list;
    c->lists.compilingMode = mode;
    c->lists.block.reset();
    c->lists.blockVertices = glshim::geometry::SoaBatch{};
    c->lists.openDriverList = 0;
}

GLSHIM_EXPORT void glEndList(void) {
    GLSHIM_ENTRY(glEndList);
    Context* c = ctx();
    if (!c) return;
    if (c->insideBeginEnd || !c->lists.compiling) return c->setError(GL_INVALID_OPERATION);
    auto& lists = c->lists;
    closeDriverSegment(*c);
    if (lists.block) {
        // An unterminated glBegin: its primitive stays open when the list runs, for the
        // vertices and glEnd that follow it (another list, or immediate mode).
        lists.block->ended = false;
        withoutThrowing(*c, [&] { closeBlock(*c); });
    }
    // NOTE: the list is replaced only now, so a list can call its old definition while compiling.
    // Out of memory for its name, the list is not defined and compilation ends all the same.
    std::size_t replaced = 0;
    withoutThrowing(*c, [&] {
        auto& slot = lists.lists[lists.compilingName];
        dropList(*c, slot);
        replaced = slot ? slot->vertices : 0;
        slot = std::move(lists.compiling);
    });
    lists.compiling.reset();
    lists.compilingName = 0;
    lists.compilingMode = 0;
    freeDriverLists(*c);
    giveBackMemory(0, replaced);
}

GLSHIM_EXPORT void glCallList(GLuint list) {
    GLSHIM_ENTRY(glCallList, list);
    const support::NonStopFloatingPoint nonStop;  // no FP trap inside glshim (support/fp_env.hpp)
    Context* c = ctx();  // legal between Begin and End
    if (!c) return;
    if (recordCommand(*c, [list](Context& cc) { callList(cc, list); })) return;
    callList(*c, list);
}

GLSHIM_EXPORT void glCallLists(GLsizei n, GLenum type, const GLvoid* lists) {
    GLSHIM_ENTRY(glCallLists, n, type, lists);
    const support::NonStopFloatingPoint nonStop;
    Context* c = ctx();
    if (!c) return;
    if (compiling(*c)) {
        // Compiled with the names dereferenced now; errors surface when the list runs.
        std::vector<GLubyte> copy;
        const bool ok = n >= 0 && validCallListsType(type) && lists;
        if (ok) {
            // Out of memory for the copy, the call is not compiled (GL_OUT_OF_MEMORY).
            const auto* bytes = static_cast<const GLubyte*>(lists);
            if (!withoutThrowing(*c, [&] {
                    copy.assign(bytes, bytes + static_cast<std::size_t>(n) * callListsElementSize(type));
                }))
                return;
        }
        const bool skip = recordCommand(*c, [n, type, ok, copy = std::move(copy)](Context& cc) {
            if (n < 0) return cc.setError(GL_INVALID_VALUE);
            if (!validCallListsType(type)) return cc.setError(GL_INVALID_ENUM);
            if (!ok) return cc.setError(GL_INVALID_VALUE);
            callLists(cc, n, type, copy.data());
        });
        if (skip) return;
    }
    if (n < 0) return c->setError(GL_INVALID_VALUE);
    if (!validCallListsType(type)) return c->setError(GL_INVALID_ENUM);
    if (n == 0) return;
    if (!lists) return c->setError(GL_INVALID_VALUE);
    callLists(*c, n, type, lists);
}

GLSHIM_EXPORT void glListBase(GLuint base) {
    GLSHIM_ENTRY(glListBase, base);
    if (Context* rc = ctx(); rc && recordCommand(*rc, [base](Context&) { glListBase(base); })) return;
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    c->lists.listBase = base;
}

GLSHIM_EXPORT void glDeleteLists(GLuint list, GLsizei range) {
    GLSHIM_ENTRY(glDeleteLists, list, range);
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    if (range < 0) return c->setError(GL_INVALID_VALUE);
    if (range == 0) return;
    // The existing names in [list, list + range − 1], the range cut at the last name (no wrap):
    // glDeleteLists(1, INT_MAX) costs what exists, not 2^31 lookups.
    auto& lists = c->lists.lists;
    const GLuint room = 0xFFFFFFFFu - list;
    const GLuint last = static_cast<GLuint>(range - 1) > room ? 0xFFFFFFFFu : list + static_cast<GLuint>(range - 1);
    const auto from = lists.lower_bound(list), to = lists.upper_bound(last);
    std::size_t gone = 0, vertices = 0;
    for (auto it = from; it != to; ++it, ++gone) {
        if (it->second) vertices += it->second->vertices;
        dropList(*c, it->second);
    }
    lists.erase(from, to);
    freeDriverLists(*c);
    giveBackMemory(gone, vertices);
}

GLSHIM_EXPORT GLboolean glIsList(GLuint list) {
    GLSHIM_ENTRY(glIsList, list);
    Context* c = ctxOutsideBeginEnd();
    if (!c) return GL_FALSE;
    return c->lists.lists.count(list) ? GL_TRUE : GL_FALSE;
}
