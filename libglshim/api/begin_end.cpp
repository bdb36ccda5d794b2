// glBegin / glEnd bookkeeping: GL 2.1 §2.6.1–2.6.3 (which commands are legal in between).
#include "api/common.hpp"

using namespace glshim::api;

GLSHIM_EXPORT void glBegin(GLenum mode) {
    Context* c = ctxOutsideBeginEnd();
    if (!c) return;
    if (mode > GL_POLYGON) return c->setError(GL_INVALID_ENUM);
    c->insideBeginEnd = true;
    c->beginMode = mode;
}

GLSHIM_EXPORT void glEnd(void) {
    Context* c = ctx();
    if (!c) return;
    if (!c->insideBeginEnd) return c->setError(GL_INVALID_OPERATION);
    c->insideBeginEnd = false;
}
