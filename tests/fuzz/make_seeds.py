#!/usr/bin/env python3
"""Writes the fuzzer's seed corpus (tests/fuzz/corpus/) in the byte format gl_call_fuzzer.cpp decodes.

Each seed is a readable sequence of GL calls: a lit scene, non-finite values, matrices and
stacks, attribute stacks, display lists, client arrays, buffer objects, hostile Begin/End use,
context changes, glshimLightVertices. The op and value tables are read from the C++ sources, so a
reordered table keeps the seeds meaning what they say; a decoder change needs this script's
encoders changed alike (then rerun: tests/fuzz/make_seeds.py).
"""
import pathlib
import re
import sys

HERE = pathlib.Path(__file__).resolve().parent


def table(source, name):
    """The entries of `name[] = {...};` in source, as stripped strings."""
    m = re.search(re.escape(name) + r"\[\]\s*=\s*\{(.*?)\};", source, re.S)
    if not m:
        sys.exit(f"make_seeds.py: no table {name}")
    body = re.sub(r"//[^\n]*", "", m.group(1))
    return [e.strip() for e in re.split(r",(?![^()]*\))", body) if e.strip()]


FUZZER = (HERE / "gl_call_fuzzer.cpp").read_text()
INPUT = (HERE / "fuzz_input.hpp").read_text()
OPS = [e.replace("OpKind::", "") for e in table(FUZZER, "kOpTable")]
FLOATS = table(INPUT, "kInterestingFloats")
ENUMS = {n: table(INPUT, n) for n in ["kLights", "kLightPnames", "kFaces", "kMaterialPnames", "kLightModelPnames",
                                      "kCaps", "kColorMaterialModes", "kMatrixModes", "kPrimitiveModes", "kArrayTypes",
                                      "kIndexTypes", "kCallListsTypes", "kBufferTargets", "kUsages", "kAccess",
                                      "kListModes"]}
ENUMS["kClientCaps"] = table(FUZZER, "kClientCaps")
POINTER_KINDS = table(FUZZER, "kPointerKinds")


class Seed:
    def __init__(self):
        self.b = bytearray()

    def u8(self, v):
        self.b.append(v & 0xFF)

    def u16(self, v):
        self.u8(v)
        self.u8(v >> 8)

    def op(self, name):
        self.u8(OPS.index(name))

    def f(self, value):
        """An interesting float, by its C++ literal or its short name in F."""
        self.u8(FLOATS.index(F.get(value, value)))

    def d(self, literal):
        self.f(literal)  # below 240: the same interesting values

    def pick(self, tab, entry):
        self.u8(ENUMS[tab].index(entry))

    def small(self, v):
        assert -8 <= v <= 31
        self.u8(v + 8)

    # ---- the calls, as decode() reads them --------------------------------------------
    def light(self, light, pname, values, form=0, ints=(0, 0, 0, 0)):
        self.op("Light"); self.u8(form); self.pick("kLights", light); self.pick("kLightPnames", pname)
        for v in values: self.f(v)
        for i in ints: self.small(i)

    def material(self, face, pname, values, form=0):
        self.op("Material"); self.u8(form); self.pick("kFaces", face); self.pick("kMaterialPnames", pname)
        for v in values: self.f(v)
        for _ in range(4): self.small(0)

    def light_model(self, pname, values, form=0, ints=(0, 0, 0, 0), color_control=None):
        self.op("LightModel"); self.u8(form); self.pick("kLightModelPnames", pname)
        for v in values: self.f(v)
        for i in ints: self.small(i)
        self.u8(255 if color_control is None else (1 if color_control == "separate" else 0))

    def enable(self, cap, on=True):
        self.op("Enable"); self.pick("kCaps", cap); self.u8(1 if on else 0)

    def color_material(self, face, mode):
        self.op("ColorMaterial"); self.pick("kFaces", face); self.pick("kColorMaterialModes", mode)

    def matrix_mode(self, mode):
        self.op("MatrixMode"); self.pick("kMatrixModes", mode)

    def simple(self, name):
        self.op(name)

    def load_matrix(self, values, mult=False, form=0):
        self.op("MultMatrix" if mult else "LoadMatrix"); self.u8(form)
        for v in values: self.f(v)

    def transform(self, name, values):
        self.op(name); self.u8(0)
        for v in values: self.f(v)

    def frustum(self, values, ortho=False):
        self.op("Ortho" if ortho else "Frustum")
        for v in values: self.d(v)

    def push_attrib(self, a, b=None):
        masks = ["LIGHTING", "ENABLE", "TRANSFORM", "CURRENT", "VIEWPORT", "POLYGON", "LIST", "ALL"]
        self.op("PushAttrib"); self.u8(masks.index(a)); self.u8(200 if b is None else masks.index(b))

    def begin(self, mode):
        self.op("Begin"); self.pick("kPrimitiveModes", mode)

    def vertex(self, x, y, z, w="1.0f"):
        self.op("Vertex"); self.u8(2)
        for v in (x, y, z, w): self.f(v)

    def normal(self, x, y, z):
        self.op("Normal"); self.u8(0)
        for _ in range(3): self.u8(0)
        for v in (x, y, z): self.f(v)

    def color(self, r, g, b, a):
        self.op("Color"); self.u8(0)
        for _ in range(4): self.u8(0)
        for v in (r, g, b, a): self.f(v)

    def rect(self, values):
        self.op("Rect")
        for v in values: self.f(v)

    def new_list(self, name, mode="GL_COMPILE"):
        self.op("NewList"); self.u8(name); self.pick("kListModes", mode)

    def call_list(self, name):
        self.op("CallList"); self.u8(name)

    def call_lists(self, n, type_, offset):
        self.op("CallLists"); self.u8(0); self.u8(n); self.pick("kCallListsTypes", type_); self.u16(offset)

    def list_base(self, base):
        self.op("ListBase"); self.u8(0); self.u8(base)

    def delete_lists(self, name, count):
        self.op("DeleteLists"); self.u8(name); self.u8(0); self.u8(count)

    def gen_lists(self, count):
        self.op("GenLists"); self.u8(0); self.u8(count)

    def bind_buffer(self, target, name):
        self.op("BindBuffer"); self.pick("kBufferTargets", target); self.u8(200 + name)

    def delete_buffer(self, name):
        self.op("DeleteBuffer"); self.pick("kBufferTargets", "GL_ARRAY_BUFFER"); self.u8(200 + name)

    def buffer_data(self, target, size, offset, usage="GL_STATIC_DRAW"):
        self.op("BufferData"); self.pick("kBufferTargets", target); self.u8(0); self.u16(size); self.u16(offset)
        self.pick("kUsages", usage); self.u8(200)

    def map_buffer(self, target, access="GL_READ_WRITE"):
        self.op("MapBuffer"); self.pick("kBufferTargets", target); self.pick("kAccess", access)

    def unmap_buffer(self, target):
        self.op("UnmapBuffer"); self.pick("kBufferTargets", target)

    def write_mapped(self, offset, data):
        self.op("WriteMapped"); self.u8(0); self.u16(offset); self.u16(len(data))
        for x in data: self.u8(x)

    def pointer(self, kind, size_byte, type_, stride, offset):
        self.op("ArrayPointer"); self.u8(POINTER_KINDS.index(kind)); self.u8(size_byte)
        if kind != "kEdgeA": self.pick("kArrayTypes", type_)
        self.u8(stride // 4); self.u16(offset); self.u8(100)

    def client_state(self, cap, on=True):
        self.op("ClientState"); self.pick("kClientCaps", cap); self.u8(1 if on else 0)

    def draw_arrays(self, mode, first, count):
        self.op("DrawArrays"); self.pick("kPrimitiveModes", mode); self.u8(0); self.u8(first); self.u8(0); self.u8(count)

    def draw_elements(self, mode, count, type_, offset):
        self.op("DrawElements"); self.pick("kPrimitiveModes", mode); self.u8(0); self.u8(count)
        self.pick("kIndexTypes", type_); self.u16(offset); self.u8(0); self.u8(0); self.u8(0); self.u8(255)

    def array_element(self, i):
        self.op("ArrayElement"); self.u8(0); self.u8(i)

    def light_vertices(self, n, offset, colors=True):
        self.op("LightVertices"); self.u8(n); self.u16(offset); self.u8(1 if colors else 0)

    def fill(self, offset, data):
        self.op("Fill"); self.u16(offset); self.u8(len(data))
        for x in data: self.u8(x)

    def precision(self, fast):
        self.op("Precision"); self.u8(1 if fast else 0)

    def no_context(self, calls):
        self.op("NoContext"); self.u8(len(calls))
        for c in calls: c(self)


F = {"0": "0.0f", "1": "1.0f", "-1": "-1.0f", "0.5": "0.5f", "2": "2.0f", "0.25": "0.25f", "3": "3.0f", "-2": "-2.0f",
     "10": "10.0f", "128": "128.0f", "90": "90.0f", "180": "180.0f", "45": "45.0f", "1e30": "1e30f", "-1e30": "-1e30f",
     "1e-30": "1e-30f", "0.8": "0.8f", "0.2": "0.2f", "0.1": "0.1f", "4": "4.0f", "5": "5.0f", "-0.5": "-0.5f",
     "nan": "std::numeric_limits<float>::quiet_NaN()", "inf": "std::numeric_limits<float>::infinity()",
     "-inf": "-std::numeric_limits<float>::infinity()", "max": "std::numeric_limits<float>::max()",
     "denorm": "std::numeric_limits<float>::denorm_min()", "1000": "1000.0f", "64": "64.0f", "129": "129.0f"}


def v(*names):
    return [F[n] for n in names]


def lit_scene(s):
    s.enable("GL_LIGHTING"); s.enable("GL_LIGHT0"); s.enable("GL_LIGHT1"); s.enable("GL_NORMALIZE")
    s.light("GL_LIGHT1", "GL_POSITION", v("1", "2", "3", "1"))
    s.light("GL_LIGHT1", "GL_DIFFUSE", v("0.8", "0.5", "0.2", "1"))
    s.light("GL_LIGHT1", "GL_SPOT_CUTOFF", v("45", "0", "0", "0"), form=1)
    s.light("GL_LIGHT1", "GL_SPOT_EXPONENT", v("10", "0", "0", "0"), form=1)
    s.light("GL_LIGHT1", "GL_LINEAR_ATTENUATION", v("0.5", "0", "0", "0"), form=1)
    s.material("GL_FRONT_AND_BACK", "GL_SPECULAR", v("0.5", "0.5", "0.5", "1"))
    s.material("GL_FRONT", "GL_SHININESS", v("128", "0", "0", "0"), form=1)
    s.light_model("GL_LIGHT_MODEL_TWO_SIDE", v("1", "0", "0", "0"), form=1)
    s.light_model("GL_LIGHT_MODEL_COLOR_CONTROL", v("0", "0", "0", "0"), form=1, color_control="separate")
    s.color_material("GL_FRONT", "GL_DIFFUSE"); s.enable("GL_COLOR_MATERIAL")
    s.begin("GL_TRIANGLES")
    for n, c in (("1", "0.5"), ("-1", "0.8"), ("0", "1")):
        s.normal("0", n, "1"); s.color(c, "0.2", "0.1", "1"); s.vertex(n, "0.5", "-2")
    s.simple("End")
    s.begin("GL_QUADS")
    for x, y in (("-1", "-1"), ("1", "-1"), ("1", "1"), ("-1", "1")):
        s.vertex(x, y, "0")
    s.simple("End")


def non_finite(s):
    lit_scene(s)
    s.light("GL_LIGHT0", "GL_DIFFUSE", v("nan", "inf", "-inf", "1"))
    s.light("GL_LIGHT1", "GL_POSITION", v("inf", "nan", "0", "denorm"))
    s.light("GL_LIGHT1", "GL_CONSTANT_ATTENUATION", v("0", "0", "0", "0"), form=1)
    s.light("GL_LIGHT1", "GL_QUADRATIC_ATTENUATION", v("inf", "0", "0", "0"), form=1)
    s.material("GL_FRONT", "GL_EMISSION", v("1e30", "-1e30", "nan", "max"))
    s.material("GL_BACK", "GL_SHININESS", v("nan", "0", "0", "0"), form=1)
    s.light_model("GL_LIGHT_MODEL_AMBIENT", v("-inf", "1e30", "denorm", "nan"))
    s.begin("GL_TRIANGLE_STRIP")
    for x in ("nan", "1e30", "-1e30", "denorm", "1"):
        s.normal(x, "0", "1e30"); s.color("inf", x, "0.5", "nan"); s.vertex(x, "1", "-2", "1e-30")
    s.simple("End")


def matrices(s):
    s.matrix_mode("GL_PROJECTION"); s.frustum(v("-1", "1", "-1", "1", "1", "10"))
    s.simple("PushMatrix"); s.simple("PushMatrix"); s.simple("PopMatrix"); s.simple("PopMatrix"); s.simple("PopMatrix")
    s.frustum(v("-1", "1", "-1", "1", "0", "10")); s.frustum(v("-1e30", "1e30", "nan", "1", "1", "inf"), ortho=True)
    s.matrix_mode("GL_MODELVIEW")
    for _ in range(34):
        s.simple("PushMatrix"); s.transform("Translate", v("1", "-2", "0.5"))
    s.transform("Rotate", v("90", "0", "0", "1")); s.transform("Scale", v("2", "1e-30", "1e30"))
    s.light("GL_LIGHT2", "GL_POSITION", v("1", "1", "1", "0"))
    s.light("GL_LIGHT2", "GL_SPOT_DIRECTION", v("0", "0", "-1", "0"))
    for _ in range(36):
        s.simple("PopMatrix")
    s.load_matrix(v("2", "0", "0", "0", "0", "0", "0", "0", "0", "0", "1", "0", "0", "0", "0", "1"))
    s.load_matrix(v("1", "0.5", "0", "0", "0", "1", "0", "0", "0", "0", "1", "0", "3", "4", "5", "1"), mult=True, form=3)
    s.enable("GL_LIGHTING"); s.enable("GL_LIGHT2"); s.enable("GL_RESCALE_NORMAL")
    s.begin("GL_POINTS"); s.normal("0", "0", "1"); s.vertex("1", "2", "3"); s.simple("End")


def attrib_stack(s):
    lit_scene(s)
    s.push_attrib("LIGHTING", "ENABLE"); s.push_attrib("ALL"); s.push_attrib("CURRENT", "TRANSFORM")
    s.enable("GL_LIGHTING", False); s.color_material("GL_BACK", "GL_EMISSION")
    s.color("0.5", "0.25", "1", "1"); s.enable("GL_CULL_FACE"); s.list_base(7)
    s.simple("PopAttrib"); s.simple("PopAttrib")
    s.material("GL_FRONT_AND_BACK", "GL_AMBIENT_AND_DIFFUSE", v("0.1", "0.2", "0.25", "0.5"))
    s.simple("PopAttrib"); s.simple("PopAttrib")
    for _ in range(17):
        s.push_attrib("VIEWPORT", "POLYGON")
    for _ in range(18):
        s.simple("PopAttrib")


def display_lists(s):
    s.gen_lists(3)
    s.new_list(1); s.enable("GL_LIGHTING"); s.transform("Translate", v("1", "0", "0")); s.call_list(2)
    s.simple("EndList")
    s.new_list(2); s.begin("GL_TRIANGLES"); s.color("1", "0", "0", "1"); s.vertex("0", "0", "0")
    s.material("GL_FRONT", "GL_DIFFUSE", v("0.5", "0.5", "0.5", "1")); s.vertex("1", "0", "0"); s.vertex("0", "1", "0")
    s.simple("EndList")  # ends inside its Begin: the primitive stays open
    s.new_list(3, "GL_COMPILE_AND_EXECUTE"); s.call_list(1); s.simple("End"); s.call_list(3); s.simple("EndList")
    s.fill(64, [1, 2, 3, 1, 2, 3, 0, 0, 0, 0, 0, 0])
    s.list_base(0); s.call_lists(6, "GL_UNSIGNED_BYTE", 64); s.call_lists(3, "GL_2_BYTES", 64)
    s.call_lists(2, "GL_DOUBLE", 64)
    s.new_list(4); s.new_list(5); s.simple("EndList"); s.simple("EndList")
    s.delete_lists(2, 1); s.call_list(1); s.call_list(3); s.delete_lists(0, 7); s.call_list(1)


def client_arrays(s):
    s.enable("GL_LIGHTING"); s.enable("GL_LIGHT0"); s.enable("GL_COLOR_MATERIAL")
    s.pointer("kVertexA", 2, "GL_FLOAT", 0, 0)      # size 4
    s.pointer("kNormalA", 0, "GL_FLOAT", 12, 256)
    s.pointer("kColorA", 1, "GL_UNSIGNED_BYTE", 4, 512)
    s.pointer("kTexA", 0, "GL_SHORT", 8, 600)
    s.client_state("GL_VERTEX_ARRAY"); s.client_state("GL_NORMAL_ARRAY"); s.client_state("GL_COLOR_ARRAY")
    s.client_state("GL_TEXTURE_COORD_ARRAY")
    s.draw_arrays("GL_TRIANGLES", 0, 12); s.draw_arrays("GL_LINE_LOOP", 3, 7)
    s.fill(1024, [0, 1, 2, 2, 1, 3, 5, 4])
    s.draw_elements("GL_TRIANGLE_STRIP", 8, "GL_UNSIGNED_BYTE", 1024)
    s.begin("GL_POINTS"); s.array_element(3); s.array_element(7); s.simple("End")
    s.new_list(6); s.draw_arrays("GL_POINTS", 2, 5); s.array_element(1); s.simple("EndList"); s.call_list(6)
    s.op("PushClientAttrib"); s.u8(0); s.client_state("GL_COLOR_ARRAY", False); s.op("PopClientAttrib")
    s.draw_arrays("GL_POLYGON", 0, 6)


def buffer_objects(s):
    s.op("GenBuffer"); s.bind_buffer("GL_ARRAY_BUFFER", 1); s.buffer_data("GL_ARRAY_BUFFER", 256, 0)
    s.pointer("kVertexA", 1, "GL_FLOAT", 16, 0)     # size 3, stride 16: 16 elements fit
    s.client_state("GL_VERTEX_ARRAY")
    s.bind_buffer("GL_ELEMENT_ARRAY_BUFFER", 2); s.fill(300, [0, 0, 1, 0, 15, 0, 16, 0])
    s.buffer_data("GL_ELEMENT_ARRAY_BUFFER", 8, 300)
    s.draw_elements("GL_POINTS", 3, "GL_UNSIGNED_SHORT", 0)  # in range
    s.draw_elements("GL_POINTS", 4, "GL_UNSIGNED_SHORT", 0)  # index 16: past the end
    s.draw_elements("GL_POINTS", 5, "GL_UNSIGNED_SHORT", 0)  # past the element buffer
    s.draw_arrays("GL_POINTS", 10, 6); s.draw_arrays("GL_POINTS", 10, 7)
    s.map_buffer("GL_ARRAY_BUFFER"); s.write_mapped(4, [0, 0, 128, 63]); s.draw_arrays("GL_POINTS", 0, 3)
    s.map_buffer("GL_ARRAY_BUFFER"); s.unmap_buffer("GL_ARRAY_BUFFER"); s.unmap_buffer("GL_ARRAY_BUFFER")
    s.op("PushClientAttrib"); s.u8(2); s.delete_buffer(1); s.draw_arrays("GL_POINTS", 0, 3)
    s.op("PopClientAttrib"); s.draw_arrays("GL_POINTS", 0, 3)


def hostile_begin_end(s):
    s.simple("End"); s.begin("GL_LINES"); s.begin("GL_POINTS"); s.vertex("0", "0", "0")
    s.op("GetError"); s.rect(v("0", "0", "1", "1")); s.enable("GL_LIGHTING"); s.simple("PushMatrix")
    s.material("GL_FRONT", "GL_SHININESS", v("129", "0", "0", "0"), form=1)
    s.vertex("1", "0", "0"); s.simple("End"); s.simple("End"); s.op("GetError")
    s.rect(v("nan", "inf", "1", "1")); s.begin("GL_POLYGON")
    for x in ("0", "1", "2"):
        s.vertex(x, "1", "0")
    s.call_list(9); s.simple("End")


def contexts(s):
    lit_scene(s)
    s.no_context([lambda t: t.enable("GL_LIGHT3"), lambda t: t.begin("GL_POINTS"),
                  lambda t: t.light("GL_LIGHT0", "GL_AMBIENT", v("1", "1", "1", "1")),
                  lambda t: t.draw_arrays("GL_POINTS", 0, 3)])
    s.new_list(2); s.begin("GL_POINTS"); s.vertex("1", "1", "1")
    s.op("Recreate")
    s.begin("GL_TRIANGLES"); s.vertex("0", "0", "0"); s.op("Recreate"); s.enable("GL_LIGHTING")


def light_vertices(s):
    lit_scene(s)
    for fast in (False, True):
        s.precision(fast); s.light_vertices(16, 0); s.light_vertices(5, 1200, colors=False)
    s.light_vertices(0, 0)


SEEDS = {"lit_scene": lit_scene, "non_finite": non_finite, "matrices": matrices, "attrib_stack": attrib_stack,
         "display_lists": display_lists, "client_arrays": client_arrays, "buffer_objects": buffer_objects,
         "hostile_begin_end": hostile_begin_end, "contexts": contexts, "light_vertices": light_vertices}

if __name__ == "__main__":
    out = HERE / "corpus"
    out.mkdir(exist_ok=True)
    for name, build in SEEDS.items():
        s = Seed()
        build(s)
        (out / f"{name}.bin").write_bytes(bytes(s.b))
        print(f"{name}.bin: {len(s.b)} bytes")
