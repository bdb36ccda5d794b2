// The driver below glshim, for every command glshim does not own: capabilities, queries, errors,
// the attribute stacks, the driver's display lists and buffer contents. One place for both
// backends over a driver (forward: a compatibility driver; core: a core-profile driver).
#pragma once

#include <GL/gl.h>

#include <cstddef>
#include <cstdint>

#include "backends/driver_buffers.hpp"

namespace glshim::backends {

// What a backend over a core-profile driver answers for itself: the capabilities and commands of
// GL 1.x the core profile lacks.
class ProfileFilter {
public:
    virtual ~ProfileFilter() = default;
    // True when the backend took glEnable/glDisable of cap; false passes it to the driver.
    virtual bool takeCapability(GLenum cap, bool on) = 0;
    // A compatibility-only command (`name`) the driver must not see: the backend says so.
    virtual void dropCommand(const char* name) = 0;
};

class DriverPassthrough {
public:
    enum class Profile { Compatibility, Core };
    explicit DriverPassthrough(Profile profile, ProfileFilter* filter = nullptr)
        : profile_(profile), filter_(filter) {}

    Profile profile() const { return profile_; }

    // A forwarded command of the compatibility profile (`name`): true when it may reach the
    // driver; on a core profile it is dropped (the backend warns once per feature).
    bool acceptsCompatibilityCommand(const char* name);
    void enableCap(GLenum cap, bool on);
    // The driver's answer (false: the driver has no glIsEnabled).
    bool isEnabledCap(GLenum cap, GLboolean* out);
    // The driver's answers (false: the driver lacks the query). On a core profile, the
    // compatibility state glshim's own drawing fixes is answered here.
    bool getBooleanv(GLenum pname, GLboolean* out);
    bool getIntegerv(GLenum pname, GLint* out);
    bool getFloatv(GLenum pname, GLfloat* out);
    bool getDoublev(GLenum pname, GLdouble* out);
    GLenum takeError();

    // glPushAttrib / glPopAttrib of the driver's own groups (texture, blend, fog, …): a
    // compatibility driver's; a core profile has no attribute stack.
    void pushAttrib(GLbitfield mask);
    void popAttrib();
    // True when popAttrib restores the driver's enables itself; otherwise glshim re-issues the
    // recorded enables a pop changed.
    bool restoresOwnAttribs() const { return profile_ == Profile::Compatibility; }
    // Counts the driver's pops: its copies of what glshim syncs are unknown after each.
    std::uint64_t restores() const { return restores_; }

    // The driver's display lists (a compatibility driver): the driver compiles the commands
    // glshim forwards into lists of its own, one per run of forwarded commands between glshim's
    // own (api/lists.cpp). newDriverList starts one (glNewList with `mode`) and returns its name
    // (0: none); endDriverList ends it; callDriverList executes one; deleteDriverList frees one.
    bool compilesLists() const;
    GLuint newDriverList(GLenum mode);
    void endDriverList();
    void callDriverList(GLuint name);
    void deleteDriverList(GLuint name);

    // The driver draws the immediate-mode vertices it buffered (glshim passed them as primitives
    // of `mode`) now rather than at its next flush.
    void flushVertices(GLenum mode);

    // The program's buffer objects are the driver's: a buffer's contents for reading until
    // unmapBuffer (driver_buffers.hpp).
    const std::uint8_t* mapBuffer(GLuint name, std::size_t* size, bool* busy) { return buffers_.map(name, size, busy); }
    void unmapBuffer(GLuint name) { buffers_.unmap(name); }

private:
    Profile profile_;
    ProfileFilter* filter_;
    std::uint64_t restores_ = 0;
    DriverBuffers buffers_;
};

}  // namespace glshim::backends
