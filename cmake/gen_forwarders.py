#!/usr/bin/env python3
"""Generates glshim's forwarders at build time: one exported, weak wrapper for every function the
system's GL, GLX, EGL and OSMesa headers declare. glshim's own definitions of a name (the entry
points it owns, in libglshim/api/) are strong and replace the weak wrapper when the library is
linked, so this script needs no list of owned names.

A wrapper is what makes glshim a complete drop-in: a handle glshim hands out for dlopen("libGL.so.1")
(api/interpose.cpp) resolves every name through glshim, and get-proc-address answers glshim's
function for every name. A GL wrapper asks glshim::api::beforeCall (api/forwarding.cpp)
whether and how the call reaches the driver: adoption of a driver context made current behind
glshim's back, errors between glBegin and glEnd (GL 2.1 §2.6.3), display-list compilation (GL 2.1
§5.4), the driver's state brought up to date; then it calls the driver's definition. A window-system
wrapper calls the driver's definition straight away.

usage: gen_forwarders.py --cxx COMPILER --out-dir DIR
writes DIR/gl_forwarders.cpp, DIR/glx_forwarders.cpp, DIR/egl_forwarders.cpp,
DIR/osmesa_forwarders.cpp, each compiled into libglshim.so."""
import argparse
import os
import re
import subprocess
import sys

# Legal between glBegin and glEnd (GL 2.1 §2.6.3, and the extension forms of the same commands).
INSIDE_OK = re.compile(r"^gl(Index(d|f|i|s|ub)v?|EvalCoord[12][df]v?|EvalPoint[12]|FogCoord[df]v?|"
                       r"MultiTexCoord[1-4](s|i|f|d|hNV)v?|VertexAttrib(I|L)?[1-4]N?(b|s|i|f|d|ub|us|ui|ui64|i64|hNV)v?|"
                       r"VertexAttribP[1-4]uiv?|VertexAttribs[1-4](s|f|d|hv)NV|SecondaryColor3(b|s|i|f|d|ub|us|ui)v?|"
                       r"Color[34](b|s|i|f|d|ub|us|ui)v?|Normal3(b|s|i|f|d)v?|TexCoord[1-4](s|i|f|d)v?|"
                       r"Vertex[234](s|i|f|d)v?|EdgeFlagv?|Material[fi]v?|CallLists?|ArrayElement|PrimitiveRestartNV)"
                       r"(ARB|EXT|NV)?$")
# GL 1.0-2.1 commands never compiled into display lists (GL 2.1 §5.4): they execute immediately.
# Used only where glshim keeps the list itself (the core backend: no driver display lists).
NOT_COMPILED = re.compile(
    r"^gl(Get|Is|Gen|Delete|RenderMode|FeedbackBuffer|SelectBuffer|ReadPixels|PixelStore|Finish|Flush|"
    r"ClientActiveTexture|AreTexturesResident|Map[A-Z]|Unmap|BufferData|BufferSubData|"
    r"CompileShader|LinkProgram|ShaderSource|CreateShader|CreateProgram|AttachShader|DetachShader|ValidateProgram|"
    r"BindAttribLocation|VertexAttribPointer|EnableVertexAttribArray|DisableVertexAttribArray|"
    r"PushClientAttrib|PopClientAttrib|ReadBuffer|"
    r"TexImage|TexSubImage|CompressedTex|CopyTex|DrawPixels|Bitmap|PolygonStipple|ColorTable|ColorSubTable|"
    r"ConvolutionFilter|SeparableFilter|Histogram|Minmax|ResetHistogram|ResetMinmax|Map1|Map2|PixelMap)")
# Commands lists never hold, beyond GL 2.1's (GL 4.6 compatibility §21.4.1 "Commands Not Usable
# In Display Lists"): they execute immediately even while a list is compiled.
NOT_COMPILED_LATER = re.compile(
    r"^gl(Get|Is|Gen|Delete|Create|Map|Unmap|Flush|Finish|ReadPixels|ReadnPixels|ClientWaitSync|FenceSync|"
    r"Buffer|NamedBuffer|CopyBufferSubData|CopyNamedBufferSubData|ClearBuffer|ClearNamedBuffer|InvalidateBuffer|"
    r"BindBuffer|BindVertexArray|VertexAttrib.*Pointer|VertexAttribBinding|VertexAttribFormat|VertexAttribIFormat|"
    r"VertexAttribLFormat|VertexBindingDivisor|BindVertexBuffer|VertexArray|EnableVertexAttribArray|"
    r"DisableVertexAttribArray|EnableVertexArray|DisableVertexArray|PrimitiveRestartIndex|PixelStore|"
    r"ShaderSource|CompileShader|LinkProgram|AttachShader|DetachShader|ValidateProgram|BindAttribLocation|"
    r"BindFragDataLocation|ProgramBinary|ProgramParameteri|ShaderBinary|ReleaseShaderCompiler|DebugMessage|"
    r"ObjectLabel|ObjectPtrLabel|PushDebugGroup|PopDebugGroup|TexStorage|TextureStorage|TexBuffer|TextureBuffer)")

# glRasterPos in all its forms (GL 2.1 §2.13): lit by glshim at its own position.
RASTER_POS = re.compile(r"^glRasterPos([234])(s|i|f|d)(v?)$")

# Pointer-taking commands of GL 1.0-2.1 whose element count is known: recorded with their data
# copied (again only where glshim keeps the list). name -> (element type, max count, count expression)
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
    "glRasterPos2sv": ("GLshort", 2, "2"), "glRasterPos3sv": ("GLshort", 3, "3"), "glRasterPos4sv": ("GLshort", 4, "4"),
    "glPointParameterfv": ("GLfloat", 3, "pname == GL_POINT_DISTANCE_ATTENUATION ? 3 : 1"),
    "glPointParameteriv": ("GLint", 3, "pname == GL_POINT_DISTANCE_ATTENUATION ? 3 : 1"),
}

APIS = {
    # name: (includes, prototype macros, name pattern, library named in errors)
    "gl": (["GL/gl.h", "GL/glext.h"], ["GL_GLEXT_PROTOTYPES"], r"gl(?!X)[A-Z]\w*", None),
    "glx": (["GL/glx.h", "GL/glxext.h"], ["GLX_GLXEXT_PROTOTYPES"], r"glX\w+", "libGL.so.1"),
    "egl": (["EGL/egl.h", "EGL/eglext.h"], ["EGL_EGLEXT_PROTOTYPES"], r"egl[A-Z]\w*", "libEGL.so.1"),
    "osmesa": (["GL/osmesa.h"], [], r"OSMesa\w+", "libOSMesa.so.8"),
}


def preprocess(cxx, includes, macros):
    src = "".join("#define %s 1\n" % m for m in macros) + "".join("#include <%s>\n" % h for h in includes)
    p = subprocess.run([cxx, "-x", "c++", "-std=c++20", "-E", "-P", "-"], input=src, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit("gen_forwarders: the preprocessor failed on %s:\n%s" % (includes, p.stderr))
    return p.stdout


def strip_attributes(text):
    # __attribute__((...)) with nested parentheses
    out, i = [], 0
    while True:
        j = text.find("__attribute__", i)
        if j < 0:
            out.append(text[i:])
            break
        out.append(text[i:j])
        k = text.index("(", j)
        depth = 0
        while True:
            if text[k] == "(":
                depth += 1
            elif text[k] == ")":
                depth -= 1
                if depth == 0:
                    break
            k += 1
        i = k + 1
    return "".join(out)


def declarations(text, name_pattern):
    """(return type, name, [params]) of every function declared at file scope."""
    text = strip_attributes(text)
    text = re.sub(r'extern\s+"C"\s*\{', "", text)
    found = {}
    for stmt in text.split(";"):
        s = " ".join(stmt.replace("}", " ").replace("{", " ").split())
        if not s or s.startswith("typedef") or "(" not in s:
            continue
        m = re.match(r"^(?:extern\s+)?(.+?)\b(%s)\s*\((.*)\)$" % name_pattern, s)
        if not m:
            continue
        ret, name, params = m.group(1).strip(), m.group(2), m.group(3).strip()
        if "(" in ret or "=" in s:
            continue
        if name in found:
            continue
        found[name] = (ret, split_params(params))
    return found


def split_params(params):
    if params in ("", "void"):
        return []
    out, depth, cur = [], 0, ""
    for ch in params:
        if ch == "(":
            depth += 1
        elif ch == ")":
            depth -= 1
        if ch == "," and depth == 0:
            out.append(cur.strip())
            cur = ""
        else:
            cur += ch
    out.append(cur.strip())
    return out


def named(params):
    """Parameters with a name each (synthesised where a header leaves one out), and the names."""
    types = {"void", "int", "unsigned", "long", "short", "char", "float", "double", "const", "Bool", "Display",
             "GLXContext", "GLXDrawable", "GLXFBConfig", "Pixmap", "Window", "Font", "GLXPixmap", "GLXPbuffer",
             "GLXWindow", "XVisualInfo", "Colormap", "Status", "int64_t", "int32_t", "uint64_t", "uint32_t"}
    out, names = [], []
    for k, p in enumerate(params):
        m = re.search(r"(\w+)\s*(\[\s*\d*\s*\])?$", p)
        last = m.group(1) if m else ""
        if p.endswith("*") or not m or last in types or re.match(r"^(GL|EGL)\w+$", last) and len(p.split()) == 1 or \
                (len(p.replace("*", " ").split()) == 1):
            n = "a%d" % k
            out.append(p + " " + n)
            names.append(n)
        else:
            out.append(p)
            names.append(last)
    return out, names


def gl_versions():
    """GL 1.0-2.1 core names (compiled by glshim itself where it keeps lists), and core-profile names."""
    gl_h = open("/usr/include/GL/gl.h").read()
    core = set(re.findall(r"GLAPI\s+[\w\s\*]+?\s*GLAPIENTRY\s+(gl\w+)\s*\(", gl_h[: gl_h.find("GL_ARB_multitexture")]))
    ext = open("/usr/include/GL/glext.h").read()
    for ver in ["1_2", "1_3", "1_4", "1_5", "2_0", "2_1"]:
        start = ext.find("#ifndef GL_VERSION_%s\n" % ver)
        end = ext.find("#endif /* GL_VERSION_%s */" % ver)
        core |= set(re.findall(r"APIENTRY\s+(gl\w+)\s*\(", ext[start:end]))
    core_profile = set(re.findall(r"APIENTRY\s+(gl\w+)\s*\(", open("/usr/include/GL/glcorearb.h").read()))
    return core, core_profile


def element_type(param):
    """The element type of a pointer parameter ("const GLfloat *v" -> "GLfloat")."""
    t = param.replace("const", " ").replace("*", " ").split()
    return t[0] if t else None


def gl_body(name, ret, plist, argnames, legacy, core_profile):
    body = []
    call_args = ", ".join(argnames)
    inside = INSIDE_OK.match(name) is not None
    ptrs = [(a, p) for a, p in zip(argnames, plist) if "*" in p]
    if inside and ret == "void" and len(ptrs) <= 1 and not (ptrs and element_type(ptrs[0][1]) in ("void", "GLvoid")):
        # A command legal between glBegin and glEnd keeps its place among a list's vertices:
        # glshim records it there itself (its vector argument copied: as many elements as the
        # name's digit says, or one).
        if not ptrs:
            body.append("    GLSHIM_COMPILE_INSIDE_BEGIN_END(%s(%s));" % (name, call_args))
        else:
            m = re.search(r"([1-4])N?(b|s|i|f|d|ub|us|ui|h)?v(ARB|NV|EXT)?$", name)
            count = int(m.group(1)) if m else 1
            ptrarg, ptype = ptrs[0]
            rec_args = ", ".join("P_" if a == ptrarg else a for a in argnames)
            body.append("    GLSHIM_COMPILE_INSIDE_BEGIN_END_V(%s, %d, %d, %s, %s(%s));"
                        % (element_type(ptype), count, count, ptrarg, name, rec_args))
    elif RASTER_POS.match(name):
        # NOTE: glshim keeps a glRasterPos in its own list even above a driver's lists: the
        # position is lit when the list runs (GL 2.1 §2.13, §5.4), which a driver list, its
        # lighting off, would not do.
        m = RASTER_POS.match(name)
        n, vector = int(m.group(1)), m.group(3) == "v"
        if vector:
            t, cnt, _ = COPY_SIZES[name]
            body.append("    GLSHIM_COMPILE_V(%s, %d, %d, %s, %s(P_));" % (t, cnt, cnt, argnames[0], name))
            comps = ["%s[%d]" % (argnames[0], k) for k in range(n)]
        else:
            body.append("    GLSHIM_COMPILE(%s(%s));" % (name, call_args))
            comps = list(argnames)
        comps = ["glshim::api::rasterCoordinate(%s)" % x for x in comps] + ["0.0f", "1.0f"][n - 2:]
        body.append("    const float p_[4] = {%s};" % ", ".join(comps) if not vector else
                    "    float p_[4] = {0.0f, 0.0f, 0.0f, 1.0f};")
        if vector:
            body.append("    for (int k_ = 0; %s && k_ < %d; ++k_) p_[k_] = glshim::api::rasterCoordinate(%s[k_]);"
                        % (argnames[0], n, argnames[0]))
        body.append("    if (!glshim::api::beforeRasterPos(%s, \"%s\", %s)) return;"
                    % (" | ".join(gl_flags(name, inside, core_profile)), name,
                       "%s ? p_ : nullptr" % argnames[0] if vector else "p_"))
        body.extend(call_driver(name, ret, call_args))
        return body
    elif name in legacy and not NOT_COMPILED.match(name) and ret == "void":
        # Where glshim keeps display lists itself (no driver lists below it), the command is
        # recorded as a call of this entry point; the driver compiles it otherwise.
        has_ptr = any("*" in p for p in plist)
        cs = COPY_SIZES.get(name)
        if has_ptr and cs:
            t, n, cnt = cs
            ptrarg = [a for a, p in zip(argnames, plist) if "*" in p][0]
            rec_args = ", ".join("P_" if a == ptrarg else a for a in argnames)
            body.append("    GLSHIM_COMPILE_FORWARDED_V(%s, %d, %s, %s, %s(%s));" % (t, n, cnt, ptrarg, name, rec_args))
        elif has_ptr:
            body.append("    glshim::api::notCompiled(\"%s\");" % name)
        else:
            body.append("    GLSHIM_COMPILE_FORWARDED(%s(%s));" % (name, call_args))
    flags = gl_flags(name, inside, core_profile)
    fl = " | ".join(flags) if flags else "0u"
    ret_default = "" if ret == "void" else " {}"
    body.append("    if (!glshim::api::beforeCall(%s, \"%s\")) return%s;" % (fl, name, ret_default))
    body.extend(call_driver(name, ret, call_args))
    return body


def gl_flags(name, inside, core_profile):
    """What the forwarder of `name` tells beforeCall about its command (forwarding.hpp CallFlags)."""
    flags = []
    if inside:
        flags.append("glshim::api::kInsideBeginEnd")
    if RASTER_POS.match(name):
        flags.append("glshim::api::kRasterPos")
    if name in core_profile:
        flags.append("glshim::api::kCoreProfile")
    if NOT_COMPILED.match(name) or NOT_COMPILED_LATER.match(name):
        flags.append("glshim::api::kNotCompiled")
    return flags


def call_driver(name, ret, call_args):
    ret_default = "" if ret == "void" else " {}"
    return ["    auto* fn_ = real_.get();",
            "    if (!fn_) return%s;" % ret_default,
            "    %sfn_(%s);" % ("" if ret == "void" else "return ", call_args)]


def ws_body(name, ret, argnames, library):
    ret_default = "" if ret == "void" else " {}"
    return [
        "    auto* fn_ = real_.get();",
        "    if (!fn_) return glshim::forward::missingDriverFunction(\"%s\", \"%s\")%s;" % (name, library,
                                                                                        "" if ret == "void" else ", decltype(fn_(%s)){}" % ", ".join(argnames)),
        "    %sfn_(%s);" % ("" if ret == "void" else "return ", ", ".join(argnames)),
    ]


def generate(api, cxx, out_dir):
    includes, macros, pattern, library = APIS[api]
    decls = declarations(preprocess(cxx, includes, macros), pattern)
    legacy, core_profile = gl_versions() if api == "gl" else (set(), set())
    out = []
    out.append("// GENERATED at build time by cmake/gen_forwarders.py from the system's %s: do not edit." % " and ".join(includes))
    out.append("// Weak exported forwarders; glshim's own definitions of a name replace them at link time.")
    for m in macros:
        out.append("#define %s 1" % m)
    if api == "gl":
        out.append('#include "api/forwarding.hpp"')
    else:
        out.append('#include "api/forwarding_ws.hpp"')
    for h in includes:
        out.append("#include <%s>" % h)
    out.append("")
    out.append("// clang-format off")
    table = []
    for name in sorted(decls):
        ret, params = decls[name]
        plist, argnames = named(params)
        pfn = "%s (*)(%s)" % (ret, ", ".join(plist) if plist else "void")
        impl = "glshim_fwd_" + name
        out.append('extern "C" {')
        out.append("__attribute__((visibility(\"hidden\"))) %s %s(%s) {" % (ret, impl, ", ".join(plist) if plist else "void"))
        out.append("    static constinit glshim::forward::Proc<%s> real_(\"%s\");" % (pfn, name))
        if api == "gl":
            out.extend(gl_body(name, ret, plist, argnames, legacy, core_profile))
        else:
            out.extend(ws_body(name, ret, argnames, library))
        out.append("}")
        out.append("}")
        out.append('extern "C" __attribute__((weak, alias("%s"), visibility("default"))) %s %s(%s);'
                   % (impl, ret, name, ", ".join(plist) if plist else "void"))
        table.append((name, impl))
    # The forwarders by name, for get-proc-address: a name whose export is still the forwarder
    # is not owned by glshim (api/interpose.cpp).
    out.append("namespace glshim::api {")
    out.append("extern const forward::ForwarderEntry k%sForwarders[];" % api.capitalize())
    out.append("extern const std::size_t k%sForwarderCount;" % api.capitalize())
    out.append("const forward::ForwarderEntry k%sForwarders[] = {" % api.capitalize())
    for name, impl in table:
        out.append('    {"%s", reinterpret_cast<void*>(&%s)},' % (name, impl))
    out.append("};")
    out.append("const std::size_t k%sForwarderCount = %d;" % (api.capitalize(), len(table)))
    out.append("}  // namespace glshim::api")
    out.append("// clang-format on")
    path = os.path.join(out_dir, "%s_forwarders.cpp" % api)
    text = "\n".join(out) + "\n"
    if not os.path.exists(path) or open(path).read() != text:
        with open(path, "w") as f:
            f.write(text)
    return len(table)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cxx", required=True)
    ap.add_argument("--out-dir", required=True)
    args = ap.parse_args()
    os.makedirs(args.out_dir, exist_ok=True)
    for api in APIS:
        generate(api, args.cxx, args.out_dir)


if __name__ == "__main__":
    main()
