// glPushAttrib / glPopAttrib for the groups glshim owns: GL 2.1 §6.1.15, Table 6.x attribute columns.
#include <map>
#include <set>

#include "api/common.hpp"
#include "api/enables.hpp"
#include "api/lists.hpp"

namespace glshim::api {
namespace {

void saveEnables(const Context& c, state::AttribEntry::Enables& e) {
    e.lighting = c.lighting().lightingEnabled;
    e.lights = c.lighting().lightEnabled;
    e.colorMaterial = c.lighting().colorMaterialEnabled;
    e.normalize = c.transform.normalizeEnabled;
    e.rescaleNormal = c.transform.rescaleNormalEnabled;
    e.other = c.other;
}

void restoreEnables(Context& c, const state::AttribEntry::Enables& e) {
    const state::LightingGroup& g = c.lighting();
    const bool cmWas = g.colorMaterialEnabled;
    if (g.lightingEnabled != e.lighting || g.lightEnabled != e.lights || g.colorMaterialEnabled != e.colorMaterial) {
        state::LightingGroup& w = c.editLighting();
        w.lightingEnabled = e.lighting;
        w.lightEnabled = e.lights;
        w.colorMaterialEnabled = e.colorMaterial;
    }
    c.transform.normalizeEnabled = e.normalize;
    c.transform.rescaleNormalEnabled = e.rescaleNormal;
    c.other = e.other;
    // Re-enabling tracking behaves as glEnable(GL_COLOR_MATERIAL) does (GL 2.1 §2.14.3).
    if (e.colorMaterial && !cmWas) applyColorMaterial(c);
}

}  // namespace
}  // namespace glshim::api

using namespace glshim::api;

GLSHIM_EXPORT void glPushAttrib(GLbitfield mask) {
    GLSHIM_ENTRY(glPushAttrib, mask);
    GLSHIM_COMPILE(glPushAttrib(mask));
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    if (static_cast<int>(c->attribStack.size()) >= c->maxAttribStackDepth) return c->setError(GL_STACK_OVERFLOW);
    glshim::state::AttribEntry e;
    e.mask = mask;
    if (mask & GL_LIGHTING_BIT) e.lighting = c->lighting();
    if (mask & GL_ENABLE_BIT) saveEnables(*c, e.enables);
    if (mask & GL_TRANSFORM_BIT) e.transform = c->transform;
    if (mask & GL_CURRENT_BIT) e.current = c->current;
    if (mask & GL_VIEWPORT_BIT) e.viewport = c->viewport;
    if (mask & GL_POLYGON_BIT) {
        e.polygon = c->polygon;
        for (GLenum cap : glshim::state::kPolygonGroupEnables) {
            const auto it = c->other.caps.find(cap);
            if (it != c->other.caps.end()) e.polygonEnables[cap] = it->second;
        }
    }
    if (mask & GL_LIST_BIT) e.listBase = c->lists.listBase;
    if (mask & GL_TEXTURE_BIT) e.activeTexture = c->activeTexture;
    c->attribStack.push_back(std::move(e));
    // The driver saves its own groups (texture, blend, fog, …) beside glshim's.
    if (c->driver()) c->driver()->pushAttrib(mask);
}

GLSHIM_EXPORT void glPopAttrib(void) {
    GLSHIM_ENTRY(glPopAttrib);
    GLSHIM_COMPILE(glPopAttrib());
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    if (c->attribStack.empty()) return c->setError(GL_STACK_UNDERFLOW);
    const glshim::state::AttribEntry e = std::move(c->attribStack.back());
    c->attribStack.pop_back();
    if (c->driver()) c->driver()->popAttrib();
    const std::map<GLenum, bool> capsBefore = c->other.caps;
    if (e.mask & GL_ENABLE_BIT) restoreEnables(*c, e.enables);
    // NOTE: the saved lighting group (materials included) is copied back last, so with tracking
    // enabled the popped material wins until the next glColor (spec notes §10). Eye-space
    // positions come back as saved, not re-transformed.
    if ((e.mask & GL_LIGHTING_BIT) && !glshim::state::sameBits(c->lighting(), e.lighting)) c->editLighting() = e.lighting;
    if (e.mask & GL_TRANSFORM_BIT) {
        // GL_TRANSFORM_BIT holds NORMALIZE/RESCALE_NORMAL too; restore the whole group.
        c->transform = e.transform;
    }
    if (e.mask & GL_CURRENT_BIT) c->writeCurrent(e.current);
    if (e.mask & GL_VIEWPORT_BIT) c->viewport = e.viewport;
    if (e.mask & GL_POLYGON_BIT) {
        c->polygon = e.polygon;
        for (GLenum cap : glshim::state::kPolygonGroupEnables) {
            const auto it = e.polygonEnables.find(cap);
            if (it != e.polygonEnables.end()) c->other.caps[cap] = it->second;
            else c->other.caps.erase(cap);  // back to its initial value
        }
    }
    if (e.mask & GL_LIST_BIT) c->lists.listBase = e.listBase;
    if (e.mask & GL_TEXTURE_BIT) c->activeTexture = e.activeTexture;  // the driver pops its own selection
    if ((e.mask & GL_ENABLE_BIT) && c->shader.used && c->backend == GLSHIM_BACKEND_FORWARD && c->backendImpl) {
        // The driver restored its own GL_VERTEX_PROGRAM_ARB.
        GLboolean on = GL_FALSE;
        if (c->driver()->isEnabledCap(GL_VERTEX_PROGRAM_ARB, &on)) c->shader.vertexProgramEnabled = on != GL_FALSE;
    }
    // A backend without the driver's own attribute stack gets the recorded enables the pop changed.
    if (c->driver() && !c->driver()->restoresOwnAttribs()) {
        auto value = [](const std::map<GLenum, bool>& caps, GLenum cap) {
            bool initial = false;
            glshim::api::otherCapInitial(cap, &initial);
            const auto it = caps.find(cap);
            return it == caps.end() ? initial : it->second;
        };
        std::set<GLenum> caps;
        for (const auto& [cap, on] : capsBefore) caps.insert(cap);
        for (const auto& [cap, on] : c->other.caps) caps.insert(cap);
        for (GLenum cap : caps) {
            const bool now = value(c->other.caps, cap);
            if (now != value(capsBefore, cap)) c->driver()->enableCap(cap, now);
        }
    }
}
