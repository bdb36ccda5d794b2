// The GL 3.3 core entry points the core backend calls, resolved in the driver below glshim (never glshim's exports).
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>

#include "backends/forward/proc.hpp"

namespace glshim::backends::core33 {

using forward::Proc;

struct CoreDriver {
    // Queries and capabilities.
    Proc<void (*)(GLenum, GLint*)> getIntegerv{"glGetIntegerv"};
    Proc<void (*)(GLenum, GLboolean*)> getBooleanv{"glGetBooleanv"};
    Proc<void (*)(GLenum, GLfloat*)> getFloatv{"glGetFloatv"};
    Proc<void (*)(GLenum, GLdouble*)> getDoublev{"glGetDoublev"};
    Proc<const GLubyte* (*)(GLenum)> getString{"glGetString"};
    Proc<GLenum (*)()> getError{"glGetError"};
    Proc<void (*)(GLenum)> enable{"glEnable"}, disable{"glDisable"}, frontFace{"glFrontFace"},
        provokingVertex{"glProvokingVertex"}, activeTexture{"glActiveTexture"};
    Proc<GLboolean (*)(GLenum)> isEnabled{"glIsEnabled"};
    Proc<void (*)(GLint, GLint, GLsizei, GLsizei)> viewport{"glViewport"};
    Proc<void (*)(GLclampd, GLclampd)> depthRange{"glDepthRange"};
    // Vertex arrays and buffers.
    Proc<void (*)(GLsizei, GLuint*)> genVertexArrays{"glGenVertexArrays"}, genBuffers{"glGenBuffers"};
    Proc<void (*)(GLuint)> bindVertexArray{"glBindVertexArray"}, enableVertexAttribArray{"glEnableVertexAttribArray"};
    Proc<void (*)(GLenum, GLuint)> bindBuffer{"glBindBuffer"};
    Proc<void (*)(GLenum, GLsizeiptr, const void*, GLenum)> bufferData{"glBufferData"};
    Proc<void (*)(GLenum, GLintptr, GLsizeiptr, const void*)> bufferSubData{"glBufferSubData"};
    Proc<void* (*)(GLenum, GLintptr, GLsizeiptr, GLbitfield)> mapBufferRange{"glMapBufferRange"};
    Proc<GLboolean (*)(GLenum)> unmapBuffer{"glUnmapBuffer"};
    Proc<void (*)(GLuint, GLint, GLenum, GLboolean, GLsizei, const void*)> vertexAttribPointer{
        "glVertexAttribPointer"};
    Proc<void (*)(GLenum, GLint, GLsizei)> drawArrays{"glDrawArrays"};
    // Programs.
    Proc<GLuint (*)(GLenum)> createShader{"glCreateShader"};
    Proc<void (*)(GLuint, GLsizei, const GLchar* const*, const GLint*)> shaderSource{"glShaderSource"};
    Proc<void (*)(GLuint)> compileShader{"glCompileShader"}, deleteShader{"glDeleteShader"},
        linkProgram{"glLinkProgram"}, useProgram{"glUseProgram"}, deleteProgram{"glDeleteProgram"};
    Proc<void (*)(GLuint, GLenum, GLint*)> getShaderiv{"glGetShaderiv"}, getProgramiv{"glGetProgramiv"};
    Proc<void (*)(GLuint, GLsizei, GLsizei*, GLchar*)> getShaderInfoLog{"glGetShaderInfoLog"},
        getProgramInfoLog{"glGetProgramInfoLog"};
    Proc<GLuint (*)()> createProgram{"glCreateProgram"};
    Proc<void (*)(GLuint, GLuint)> attachShader{"glAttachShader"};
    Proc<GLint (*)(GLuint, const GLchar*)> getUniformLocation{"glGetUniformLocation"};
    Proc<void (*)(GLint, GLsizei, GLboolean, const GLfloat*)> uniformMatrix4fv{"glUniformMatrix4fv"};
    Proc<void (*)(GLint, GLint)> uniform1i{"glUniform1i"};

    // True when every entry point the backend draws with resolved.
    bool complete();
};

CoreDriver& coreDriver();

}  // namespace glshim::backends::core33
