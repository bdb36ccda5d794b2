// Naming the GL 1.x features the core profile removed (GL 3.2 core, appendix E) and warning once per feature.
#include "backends/core33/legacy_features.hpp"

#include <GL/glext.h>

#include <atomic>
#include <cstring>
#include <mutex>
#include <set>
#include <string>

#include "support/log.hpp"

namespace glshim::backends::core33 {

namespace {

struct Prefix {
    const char* prefix;  // of the name after "gl"
    const char* feature;
};

// First match wins: the more specific prefixes come first.
constexpr Prefix kCommandFeatures[] = {
    {"GetTexEnv", "the texture environment"},
    {"GetTexGen", "texture coordinate generation"},
    {"GetClipPlane", "user clip planes"},
    {"GetPolygonStipple", "polygon stipple"},
    {"GetPixelMap", "pixel maps"},
    {"GetMap", "evaluators"},
    {"GetColorTable", "the imaging subset"},
    {"GetConvolution", "the imaging subset"},
    {"GetSeparableFilter", "the imaging subset"},
    {"GetHistogram", "the imaging subset"},
    {"GetMinmax", "the imaging subset"},
    {"TexEnv", "the texture environment"},
    {"TexGen", "texture coordinate generation"},
    {"FogCoord", "fog"},
    {"Fog", "fog"},
    {"AlphaFunc", "the alpha test"},
    {"ClipPlane", "user clip planes"},
    {"PolygonStipple", "polygon stipple"},
    {"LineStipple", "line stipple"},
    {"RasterPos", "the raster position"},
    {"WindowPos", "the raster position"},
    {"Bitmap", "bitmaps"},
    {"DrawPixels", "pixel rectangles"},
    {"CopyPixels", "pixel rectangles"},
    {"PixelZoom", "pixel zoom"},
    {"PixelTransfer", "pixel transfer"},
    {"PixelMap", "pixel maps"},
    {"Accum", "the accumulation buffer"},
    {"ClearAccum", "the accumulation buffer"},
    {"ClearIndex", "color-index mode"},
    {"IndexMask", "color-index mode"},
    {"Index", "color-index mode"},
    {"EvalCoord", "evaluators"},
    {"EvalMesh", "evaluators"},
    {"EvalPoint", "evaluators"},
    {"MapGrid", "evaluators"},
    {"Map1", "evaluators"},
    {"Map2", "evaluators"},
    {"RenderMode", "selection and feedback"},
    {"FeedbackBuffer", "selection and feedback"},
    {"PassThrough", "selection and feedback"},
    {"SelectBuffer", "selection and feedback"},
    {"InitNames", "selection and feedback"},
    {"LoadName", "selection and feedback"},
    {"PushName", "selection and feedback"},
    {"PopName", "selection and feedback"},
    {"ColorTable", "the imaging subset"},
    {"ColorSubTable", "the imaging subset"},
    {"CopyColor", "the imaging subset"},
    {"Convolution", "the imaging subset"},
    {"CopyConvolution", "the imaging subset"},
    {"SeparableFilter", "the imaging subset"},
    {"Histogram", "the imaging subset"},
    {"ResetHistogram", "the imaging subset"},
    {"Minmax", "the imaging subset"},
    {"ResetMinmax", "the imaging subset"},
    {"AreTexturesResident", "texture residency"},
    {"PrioritizeTextures", "texture residency"},
    {"MultiTexCoord", "fixed-function multitexture coordinates"},
    {"ClientActiveTexture", "fixed-function multitexture coordinate arrays"},
};

struct Cap {
    GLenum cap;
    const char* name;
    const char* feature;
};

constexpr Cap kLegacyCaps[] = {
    {GL_ALPHA_TEST, "GL_ALPHA_TEST", "the alpha test"},
    {GL_FOG, "GL_FOG", "fog"},
    {GL_LINE_STIPPLE, "GL_LINE_STIPPLE", "line stipple"},
    {GL_POLYGON_STIPPLE, "GL_POLYGON_STIPPLE", "polygon stipple"},
    {GL_POINT_SMOOTH, "GL_POINT_SMOOTH", "point smoothing"},
    {GL_POINT_SPRITE, "GL_POINT_SPRITE", "point sprites"},
    {GL_INDEX_LOGIC_OP, "GL_INDEX_LOGIC_OP", "color-index mode"},
    {GL_AUTO_NORMAL, "GL_AUTO_NORMAL", "evaluators"},
    {GL_MAP1_COLOR_4, "GL_MAP1_COLOR_4", "evaluators"},
    {GL_MAP1_INDEX, "GL_MAP1_INDEX", "evaluators"},
    {GL_MAP1_NORMAL, "GL_MAP1_NORMAL", "evaluators"},
    {GL_MAP1_TEXTURE_COORD_1, "GL_MAP1_TEXTURE_COORD_1", "evaluators"},
    {GL_MAP1_TEXTURE_COORD_2, "GL_MAP1_TEXTURE_COORD_2", "evaluators"},
    {GL_MAP1_TEXTURE_COORD_3, "GL_MAP1_TEXTURE_COORD_3", "evaluators"},
    {GL_MAP1_TEXTURE_COORD_4, "GL_MAP1_TEXTURE_COORD_4", "evaluators"},
    {GL_MAP1_VERTEX_3, "GL_MAP1_VERTEX_3", "evaluators"},
    {GL_MAP1_VERTEX_4, "GL_MAP1_VERTEX_4", "evaluators"},
    {GL_MAP2_COLOR_4, "GL_MAP2_COLOR_4", "evaluators"},
    {GL_MAP2_INDEX, "GL_MAP2_INDEX", "evaluators"},
    {GL_MAP2_NORMAL, "GL_MAP2_NORMAL", "evaluators"},
    {GL_MAP2_TEXTURE_COORD_1, "GL_MAP2_TEXTURE_COORD_1", "evaluators"},
    {GL_MAP2_TEXTURE_COORD_2, "GL_MAP2_TEXTURE_COORD_2", "evaluators"},
    {GL_MAP2_TEXTURE_COORD_3, "GL_MAP2_TEXTURE_COORD_3", "evaluators"},
    {GL_MAP2_TEXTURE_COORD_4, "GL_MAP2_TEXTURE_COORD_4", "evaluators"},
    {GL_MAP2_VERTEX_3, "GL_MAP2_VERTEX_3", "evaluators"},
    {GL_MAP2_VERTEX_4, "GL_MAP2_VERTEX_4", "evaluators"},
    {GL_TEXTURE_GEN_S, "GL_TEXTURE_GEN_S", "texture coordinate generation"},
    {GL_TEXTURE_GEN_T, "GL_TEXTURE_GEN_T", "texture coordinate generation"},
    {GL_TEXTURE_GEN_R, "GL_TEXTURE_GEN_R", "texture coordinate generation"},
    {GL_TEXTURE_GEN_Q, "GL_TEXTURE_GEN_Q", "texture coordinate generation"},
    // NOTE: GL_CLIP_PLANEi is GL_CLIP_DISTANCEi in the core profile, but the plane equations
    // (glClipPlane) never reach a core driver and the backend's shaders write no gl_ClipDistance.
    {GL_CLIP_PLANE0, "GL_CLIP_PLANE0", "user clip planes"},
    {GL_CLIP_PLANE1, "GL_CLIP_PLANE1", "user clip planes"},
    {GL_CLIP_PLANE2, "GL_CLIP_PLANE2", "user clip planes"},
    {GL_CLIP_PLANE3, "GL_CLIP_PLANE3", "user clip planes"},
    {GL_CLIP_PLANE4, "GL_CLIP_PLANE4", "user clip planes"},
    {GL_CLIP_PLANE5, "GL_CLIP_PLANE5", "user clip planes"},
    {GL_TEXTURE_1D, "GL_TEXTURE_1D", "fixed-function 1D texturing"},
    {GL_TEXTURE_3D, "GL_TEXTURE_3D", "fixed-function 3D texturing"},
    {GL_TEXTURE_CUBE_MAP, "GL_TEXTURE_CUBE_MAP", "fixed-function cube map texturing"},
    {GL_TEXTURE_RECTANGLE, "GL_TEXTURE_RECTANGLE", "fixed-function rectangle texturing"},
    {GL_VERTEX_PROGRAM_TWO_SIDE, "GL_VERTEX_PROGRAM_TWO_SIDE", "two-sided vertex program colors"},
    {GL_COLOR_TABLE, "GL_COLOR_TABLE", "the imaging subset"},
    {GL_POST_CONVOLUTION_COLOR_TABLE, "GL_POST_CONVOLUTION_COLOR_TABLE", "the imaging subset"},
    {GL_POST_COLOR_MATRIX_COLOR_TABLE, "GL_POST_COLOR_MATRIX_COLOR_TABLE", "the imaging subset"},
    {GL_CONVOLUTION_1D, "GL_CONVOLUTION_1D", "the imaging subset"},
    {GL_CONVOLUTION_2D, "GL_CONVOLUTION_2D", "the imaging subset"},
    {GL_SEPARABLE_2D, "GL_SEPARABLE_2D", "the imaging subset"},
    {GL_HISTOGRAM, "GL_HISTOGRAM", "the imaging subset"},
    {GL_MINMAX, "GL_MINMAX", "the imaging subset"},
};

const Cap* findCap(GLenum cap) {
    for (const Cap& c : kLegacyCaps)
        if (c.cap == cap) return &c;
    return nullptr;
}

std::atomic<std::uint64_t> gDropped{0};

struct CStrLess {
    bool operator()(const char* a, const char* b) const { return std::strcmp(a, b) < 0; }
};

// One warning per feature, whichever command or capability reached it first; the message is
// only built for that first one (legacy programs may call glTexEnv every frame).
bool firstTime(const char* feature) {
    static std::mutex m;
    static std::set<const char*, CStrLess> seen;  // the features are string literals
    std::lock_guard<std::mutex> lock(m);
    return seen.insert(feature).second;
}

template <typename Message>
void warnFeatureOnce(const char* feature, Message message) {
    if (firstTime(feature)) support::warnOnce(message());
}

}  // namespace

const char* legacyCommandFeature(const char* name) {
    if (!name || std::strncmp(name, "gl", 2) != 0) return "this fixed-function command";
    for (const Prefix& p : kCommandFeatures)
        if (std::strncmp(name + 2, p.prefix, std::strlen(p.prefix)) == 0) return p.feature;
    return "this fixed-function command";
}

const char* legacyCapFeature(GLenum cap) {
    const Cap* c = findCap(cap);
    return c ? c->feature : nullptr;
}

const char* legacyCapName(GLenum cap) {
    const Cap* c = findCap(cap);
    return c ? c->name : nullptr;
}

void dropLegacyCommand(const char* name) {
    gDropped.fetch_add(1, std::memory_order_relaxed);
    const char* feature = legacyCommandFeature(name);
    warnFeatureOnce(feature, [&] {
        return std::string(name ? name : "?") + ": " + feature +
               " has no core-profile equivalent; ignored by the core backend";
    });
}

void dropLegacyCap(GLenum cap) {
    gDropped.fetch_add(1, std::memory_order_relaxed);
    const Cap* c = findCap(cap);
    if (!c) return;
    warnFeatureOnce(c->feature, [&] {
        return std::string("glEnable(") + c->name + "): " + c->feature +
               " has no core-profile equivalent; ignored by the core backend";
    });
}

void warnNotEmulated(const char* what, const char* feature) {
    warnFeatureOnce(feature, [&] {
        return std::string(what) + ": " + feature + " is not emulated by the core backend; ignored";
    });
}

std::uint64_t droppedLegacyCalls() { return gDropped.load(std::memory_order_relaxed); }

}  // namespace glshim::backends::core33
