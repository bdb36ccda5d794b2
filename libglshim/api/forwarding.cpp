// The per-call hook of glshim's generated forwarders: errors between Begin and End, display lists, driver sync (GL 2.1 §2.6.3, §5.4).
#include "api/forwarding.hpp"

#include <string>

#include "api/passthrough.hpp"
#include "backends/forward/driver_libraries.hpp"
#include "api/context.hpp"
#include "support/fp_env.hpp"
#include "support/log.hpp"

namespace glshim::api {

namespace {

bool before(unsigned flags, const char* name, const float* rasterPosition) {
    Context* c = api::current();
    if (!c) {
        // Not glshim's context: a driver context glshim does not serve goes as issued; one made
        // current behind glshim's back is adopted; with none current the call does nothing.
        if (api::resolveNoContext(name)) return true;
        c = api::current();
        if (!c) return false;
    }
    if (api::compiling(*c) && c->lists.block && c->insideBeginEnd && !(flags & (kInsideBeginEnd | kNotCompiled))) {
        // NOTE: GL_COMPILE_AND_EXECUTE, the list's glBegin executed: the command is illegal here,
        // and where a list's glBegin … glEnd replays too; the list keeps the error it raises
        // there (GL 2.1 §5.4: errors at execution). (Under GL_COMPILE the driver's list keeps it.)
        api::recordCommand(*c, [](Context& cc) { cc.setError(GL_INVALID_OPERATION); });
    }
    if (c->insideBeginEnd && !(flags & kInsideBeginEnd)) {
        c->setError(GL_INVALID_OPERATION);
        return false;
    }
    if (!c->driver()) return false;
    // NOTE: a core driver would raise GL_INVALID_OPERATION (or crash on a missing entry) for a
    // command it lacks; the program asked for fixed-function behaviour glshim does not emulate:
    // the backend says so once.
    if (!(flags & kCoreProfile) && !c->driver()->acceptsCompatibilityCommand(name)) return false;
    if (api::compiling(*c) && c->driver()->compilesLists()) {
        if (c->lists.block && (flags & kInsideBeginEnd)) {
            // Recorded by glshim among the vertices of the list's glBegin (the generated
            // forwarder did); here it executes too (GL_COMPILE_AND_EXECUTE).
        } else if (flags & kRasterPos) {
            // NOTE: recorded by glshim (the generated forwarder did), not the driver: the list
            // lights it when it runs, by the lighting of that moment (GL 2.1 §5.4); here it
            // executes too (GL_COMPILE_AND_EXECUTE).
        } else if (c->passthroughBegin) {
            // NOTE: the driver is between glBegin and glEnd (GL_COMPILE_AND_EXECUTE): it can start
            // no list there; the command executes and the list does not keep it.
            notCompiled(name);
        } else {
            // The driver compiles the command (or executes it, as GL 2.1 §5.4 says for the commands
            // lists do not hold) into its own list, in order among glshim's commands.
            api::openDriverSegment(*c);
            return true;
        }
    }
    if (c->passthroughBegin) {
        // NOTE: the driver is between its own glBegin and glEnd: only the attributes set so far
        // go first (the program's order); no state command may reach it now.
        api::flushPassthroughAttributes(*c);
        return true;
    }
    // NOTE: the driver's copy of glshim's state changes only with glshim's own entry points; a
    // raster position samples the lit color, which the last sync may not have given.
    if (c->stateEpoch == c->syncedEpoch && !(flags & kRasterPos)) return true;
    if ((flags & kRasterPos) && api::vertexStageIsProgram(*c)) {
        // The program's vertex shader processes the raster position (GL 2.1 §2.13): it reads the
        // current values unlit and the lighting state glshim keeps.
        api::syncForPassThrough(*c);
        c->syncedEpoch = c->stateEpoch;
        return true;
    }
    const support::NonStopFloatingPoint nonStop;  // driverSync lights the raster position
    const bool lit = (flags & kRasterPos) && c->lighting().lightingEnabled;
    c->backendImpl->sync(geometry::driverSync(*c, (flags & kRasterPos) ? rasterPosition : nullptr));
    c->syncedEpoch = lit ? ~std::uint64_t{0} : c->stateEpoch;
    return true;
}

}  // namespace

bool beforeCall(unsigned flags, const char* name) { return before(flags, name, nullptr); }

bool beforeRasterPos(unsigned flags, const char* name, const float* position) {
    return before(flags | kRasterPos, name, position);
}

bool compilesInGlshim(Context& c) { return !(c.driver() && c.driver()->compilesLists()); }

void notCompiled(const char* name) {
    Context* c = api::current();
    if (!c || !api::compiling(*c) || (!compilesInGlshim(*c) && !c->passthroughBegin)) return;
    support::warnOnce(std::string(name) + " is not recorded in display lists; it executes immediately");
}

}  // namespace glshim::api
