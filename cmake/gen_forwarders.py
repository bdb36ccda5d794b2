#!/usr/bin/env python3
"""Generates libglshim/backends/forward/forwarders_generated.cpp: one exported wrapper per GL 1.0-2.1
entry point that glshim does not implement itself. Each wrapper records itself into a display list
being compiled (so it keeps its place among the commands glshim owns), rejects commands that are
illegal between glBegin and glEnd, and otherwise calls the driver's definition. Each wrapper also
tells the hook whether the command exists in the core profile (its name is declared by glcorearb.h):
under the core backend the others are dropped with one warning per feature.

Regenerate (after adding owned entry points) with:
  python3 cmake/gen_forwarders.py build/lib/libglshim.so [OWNED_NAME...] > libglshim/backends/forward/forwarders_generated.cpp
where the library given must be built WITHOUT the generated file's symbols being the only definitions
(the script takes every symbol the library defines outside this file as owned)."""
import re
import subprocess
import sys

HEADERS = ["/usr/include/GL/gl.h", "/usr/include/GL/glext.h"]
# The core-profile API: a forwarded command not declared here never reaches a core driver.
CORE_HEADER = "/usr/include/GL/glcorearb.h"

# Legal between glBegin and glEnd (GL 2.1 §2.6.3) among the forwarded commands.
INSIDE_OK = re.compile(r"^gl(Index|EvalCoord|EvalPoint|FogCoord|MultiTexCoord|VertexAttrib)")
# Never compiled into display lists (GL 2.1 §5.4): they execute immediately.
NOT_COMPILED = re.compile(
    r"^gl(Get|Is|Gen|Delete|RenderMode|FeedbackBuffer|SelectBuffer|ReadPixels|PixelStore|Finish|Flush|"
    r"ClientActiveTexture|AreTexturesResident|Map[A-Z]|Unmap|BufferData|BufferSubData|"
    r"CompileShader|LinkProgram|ShaderSource|CreateShader|CreateProgram|AttachShader|DetachShader|ValidateProgram|"
    r"BindAttribLocation|Flush|VertexAttribPointer|EnableVertexAttribArray|DisableVertexAttribArray|"
    r"PushClientAttrib|PopClientAttrib|ReadBuffer|"
    r"TexImage|TexSubImage|CompressedTex|CopyTex|DrawPixels|Bitmap|PolygonStipple|ColorTable|ColorSubTable|"
    r"ConvolutionFilter|SeparableFilter|Histogram|Minmax|ResetHistogram|ResetMinmax|Map1|Map2|PixelMap|"
    r"Lightf?v)")
# Pointer-taking commands whose element count is known: compiled with their data copied.
# name -> (element type, max count, count expression in terms of the arguments)
COPY_SIZES = {
    "glFogfv": ("GLfloat", 4, "pname == GL_FOG_COLOR ? 4 : 1"),
    "glFogiv": ("GLint", 4, "pname == GL_FOG_COLOR ? 4 : 1"),
    "glTexEnvfv": ("GLfloat", 4, "pname == GL_TEXTURE_ENV_COLOR ? 4 : 1"),
    "glTexEnviv": ("GLint", 4, "pname == GL_TEXTURE_ENV_COLOR ? 4 : 1"),
    "glTexGenfv": ("GLfloat", 4, "(pname == GL_OBJECT_PLANE || pname == GL_EYE_PLANE) ? 4 : 1"),
    "glTexGendv": ("GLdouble", 4, "(pname == GL_OBJECT_PLANE || pname == GL_EYE_PLANE) ? 4 : 1"),
    "glTexGeniv": ("GLint", 4, "(pname == GL_OBJECT_PLANE || pname == GL_EYE_PLANE) ? 4 : 1"),
    "glTexParameterfv": ("GLfloat", 4, "pname == GL_TEXTURE_BORDER_COLOR ? 4 : 1"),
    "glTexParameteriv": ("GLint", 4, "pname == GL_TEXTURE_BORDER_COLOR ? 4 : 1"),
    "glClipPlane": ("GLdouble", 4, "4"),
    "glRasterPos2fv": ("GLfloat", 2, "2"), "glRasterPos3fv": ("GLfloat", 3, "3"), "glRasterPos4fv": ("GLfloat", 4, "4"),
    "glRasterPos2dv": ("GLdouble", 2, "2"), "glRasterPos3dv": ("GLdouble", 3, "3"), "glRasterPos4dv": ("GLdouble", 4, "4"),
    "glRasterPos2iv": ("GLint", 2, "2"), "glRasterPos3iv": ("GLint", 3, "3"), "glRasterPos4iv": ("GLint", 4, "4"),
    "glPointParameterfv": ("GLfloat", 3, "pname == GL_POINT_DISTANCE_ATTENUATION ? 3 : 1"),
    "glPointParameteriv": ("GLint", 3, "pname == GL_POINT_DISTANCE_ATTENUATION ? 3 : 1"),
}


def prototypes():
    seen = {}
    for h in HEADERS:
        text = open(h).read()
        for m in re.finditer(r"GLAPI\s+([\w\s\*]+?)\s*(?:GLAPIENTRY|APIENTRY)\s+(gl\w+)\s*\(([^;]*?)\)\s*;", text):
            ret, name, params = m.group(1).strip(), m.group(2), " ".join(m.group(3).split())
            if name in seen or name.endswith(("ARB", "EXT", "NV", "ATI", "SGIS", "MESA", "APPLE", "IBM", "SUN",
                                             "SGIX", "HP", "INTEL", "OES", "KHR", "AMD", "GREMEDY", "3DFX", "PGI",
                                             "WIN", "INGR", "OML", "S3", "SGI", "REND", "QCOM", "OVR")):
                continue
            seen[name] = (ret, params)
    return seen


def version_ok(name, text_index):
    return True


def main():
    lib = sys.argv[1]
    nm = subprocess.run(["nm", "-D", "--defined-only", lib], capture_output=True, text=True, check=True).stdout
    owned = {line.split()[-1] for line in nm.splitlines() if line.split()[-1].startswith("gl")}
    owned |= set(sys.argv[2:])  # further owned names not in that library yet
    # Only the GL 1.0-2.1 core: gl.h's core block and glext.h's GL_VERSION_1_2..2_1 blocks.
    core = set()
    gl_h = open(HEADERS[0]).read()
    for m in re.finditer(r"GLAPI\s+[\w\s\*]+?\s*GLAPIENTRY\s+(gl\w+)\s*\(", gl_h[: gl_h.find("GL_ARB_multitexture")]):
        core.add(m.group(1))
    ext = open(HEADERS[1]).read()
    for ver in ["1_2", "1_3", "1_4", "1_5", "2_0", "2_1"]:
        start = ext.find("#ifndef GL_VERSION_%s\n" % ver)
        end = ext.find("#endif /* GL_VERSION_%s */" % ver)
        for m in re.finditer(r"APIENTRY\s+(gl\w+)\s*\(", ext[start:end]):
            core.add(m.group(1))
    protos = prototypes()
    core_profile = set(re.findall(r"APIENTRY\s+(gl\w+)\s*\(", open(CORE_HEADER).read()))
    out = []
    out.append("// GENERATED by cmake/gen_forwarders.py from the GL headers: do not edit.")
    out.append("// Forwarded GL entry points: display-list recording, Begin/End errors, then the driver (GL 2.1 §2.6.3, §5.4);")
    out.append("// under the core backend only the commands glcorearb.h declares reach the driver (issue 4).")
    out.append('#include "backends/forward/forwarding.hpp"')
    out.append("")
    out.append("// clang-format off")
    for name in sorted(core):
        if name in owned or name not in protos:
            continue
        ret, params = protos[name]
        plist = [] if params in ("void", "") else [p.strip() for p in params.split(",")]
        argnames = []
        for p in plist:
            n = re.findall(r"(\w+)\s*(?:\[\d*\])?$", p)[0]
            argnames.append(n)
        call_args = ", ".join(argnames)
        has_ptr = any("*" in p for p in plist)
        pfn = "%s (*)(%s)" % (ret, ", ".join(plist) if plist else "void")
        body = []
        body.append("    static glshim::forward::Proc<%s> real_(\"%s\");" % (pfn, name))
        compiled = not NOT_COMPILED.match(name) and ret == "void"
        if compiled and has_ptr:
            cs = COPY_SIZES.get(name)
            if cs:
                t, n, cnt = cs
                ptrarg = [a for a, p in zip(argnames, plist) if "*" in p][0]
                rec_args = ", ".join("P_" if a == ptrarg else a for a in argnames)
                body.append("    GLSHIM_COMPILE_V(%s, %d, %s, %s, %s(%s));" % (t, n, cnt, ptrarg, name, rec_args))
            else:
                body.append("    glshim::forward::notCompiled(\"%s\");" % name)
        elif compiled:
            body.append("    GLSHIM_COMPILE(%s(%s));" % (name, call_args))
        if not INSIDE_OK.match(name):
            body.append("    if (glshim::forward::illegalInsideBeginEnd()) return%s;" % ("" if ret == "void" else " {}"))
        body.append("    auto* fn_ = real_.get();")
        body.append("    if (!glshim::forward::beforeForwardedCall(%s, %s, \"%s\") || !fn_) return%s;"
                    % ("true" if name.startswith("glRasterPos") else "false",
                       "true" if name in core_profile else "false", name, "" if ret == "void" else " {}"))
        body.append("    %sfn_(%s);" % ("" if ret == "void" else "return ", call_args))
        out.append("GLSHIM_EXPORT %s %s(%s) {" % (ret, name, ", ".join(plist) if plist else "void"))
        out.extend(body)
        out.append("}")
    out.append("// clang-format on")
    print("\n".join(out))


if __name__ == "__main__":
    main()
