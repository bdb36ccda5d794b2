// The GL libraries below glshim: handles the program dlopened, and the system's libraries found by
// their real paths (LD_LIBRARY_PATH without glshim's own directories, the loader's cache, the
// standard directories) when glshim stands in for them or the linker dropped them (--as-needed).
#include "backends/forward/driver_libraries.hpp"

#include <dlfcn.h>
#include <limits.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <mutex>
#include <string>
#include <vector>

namespace glshim::forward {

namespace {

constexpr int kLibraries = static_cast<int>(Library::Count);
constexpr const char* kSonames[kLibraries] = {"libGL.so.1", "libOpenGL.so.0", "libGLX.so.0", "libEGL.so.1",
                                              "libOSMesa.so.8"};
// The file-name stems a program may dlopen for each library (libGL.so, libGL.so.1, …).
constexpr const char* kStems[kLibraries] = {"libGL.so", "libOpenGL.so", "libGLX.so", "libEGL.so", "libOSMesa.so"};

__thread Platform tPlatform __attribute__((tls_model("initial-exec"))) = Platform::None;

using DlopenFn = void* (*)(const char*, int);

struct Handles {
    // Recursive: loading a library runs its constructors, and loading libGL.so.1 loads libGLX.so.0.
    std::recursive_mutex mutex;
    std::array<std::atomic<void*>, kLibraries> program{};  // handles of the program's own dlopen
    std::array<std::atomic<void*>, kLibraries> system{};   // libraries glshim loaded itself
    std::array<bool, kLibraries> tried{};                  // systemLibrary looked for it (guarded)
};

Handles& handles() {
    static Handles* h = new Handles;  // never destroyed: used by late destructors and atexit
    return *h;
}

std::string realPathOf(const std::string& p) {
    char buf[PATH_MAX];
    return realpath(p.c_str(), buf) ? std::string(buf) : std::string();
}

std::string directoryOf(const std::string& p) {
    const std::size_t slash = p.rfind('/');
    return slash == std::string::npos ? std::string(".") : p.substr(0, slash);
}

// The directories glshim itself lives in: its own and the drop-in directory beside it.
bool isGlshimDirectory(const std::string& dir) {
    static const std::string self = directoryOf(realPathOf(selfPath()));
    const std::string real = realPathOf(dir);
    return !real.empty() && (real == self || real == self + "/dropin");
}

bool isGlshimFile(const std::string& path) {
    static const std::string self = realPathOf(selfPath());
    return realPathOf(path) == self;
}

bool exists(const std::string& path) {
    struct stat st {};
    return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

// Paths the loader's cache (/etc/ld.so.cache, glibc's "glibc-ld.so.cache1.1" format) gives for soname.
std::vector<std::string> cachedPaths(const char* soname) {
    std::vector<std::string> out;
    std::ifstream f("/etc/ld.so.cache", std::ios::binary);
    if (!f) return out;
    const std::string data((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    static const char kMagic[] = "glibc-ld.so.cache1.1";
    std::size_t base = data.find(kMagic);  // after an old-format cache, if one precedes it
    if (base == std::string::npos) return out;
    constexpr std::size_t kHeader = 48, kEntry = 24;
    if (data.size() < base + kHeader) return out;
    std::uint32_t n = 0;
    std::memcpy(&n, data.data() + base + 20, 4);
    for (std::uint32_t i = 0; i < n; ++i) {
        const std::size_t e = base + kHeader + static_cast<std::size_t>(i) * kEntry;
        if (e + kEntry > data.size()) break;
        std::uint32_t key = 0, value = 0;
        std::memcpy(&key, data.data() + e + 4, 4);
        std::memcpy(&value, data.data() + e + 8, 4);
        if (base + key >= data.size() || base + value >= data.size()) continue;
        if (std::strcmp(data.c_str() + base + key, soname) == 0) out.emplace_back(data.c_str() + base + value);
    }
    return out;
}

// Every place the system's soname may be, glshim's own directories left out.
std::vector<std::string> candidatePaths(const char* soname) {
    std::vector<std::string> dirs;
    if (const char* llp = std::getenv("LD_LIBRARY_PATH")) {
        std::string s(llp);
        for (std::size_t at = 0; at <= s.size();) {
            const std::size_t colon = s.find(':', at);
            const std::string d = s.substr(at, colon == std::string::npos ? std::string::npos : colon - at);
            if (!d.empty() && !isGlshimDirectory(d)) dirs.push_back(d);
            if (colon == std::string::npos) break;
            at = colon + 1;
        }
    }
    std::vector<std::string> out;
    for (const std::string& d : dirs) out.push_back(d + "/" + soname);
    for (const std::string& p : cachedPaths(soname)) out.push_back(p);
    // The multiarch directory of the C library (Debian, Ubuntu), then the usual ones.
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&std::printf), &info) && info.dli_fname) {
        const std::string libc = directoryOf(realPathOf(info.dli_fname));
        out.push_back(libc + "/" + soname);
        if (libc.rfind("/lib/", 0) == 0) out.push_back("/usr" + libc + "/" + soname);
    }
    for (const char* d : {"/usr/lib64", "/lib64", "/usr/lib", "/lib"}) out.push_back(std::string(d) + "/" + soname);
    return out;
}

void* loadSystem(Library lib) {
    const char* soname = sonameOf(lib);
    // Under GLVND, libGL.so.1 needs libGLX.so.0's internals: the real one first, so that the real
    // libGL binds to it even where the name libGLX.so.0 is glshim's (the drop-in directory).
    if (lib == Library::GL) systemLibrary(Library::GLX);
    for (const std::string& path : candidatePaths(soname)) {
        if (!exists(path) || isGlshimFile(path)) continue;
        if (void* h = realDlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL)) return h;
    }
    return nullptr;
}

}  // namespace

const char* sonameOf(Library lib) { return kSonames[static_cast<int>(lib)]; }

Library libraryOfFileName(const char* fileName) {
    if (!fileName) return Library::Count;
    const char* base = std::strrchr(fileName, '/');
    base = base ? base + 1 : fileName;
    for (int k = 0; k < kLibraries; ++k) {
        const std::size_t n = std::strlen(kStems[k]);
        if (std::strncmp(base, kStems[k], n) != 0) continue;
        // libGL.so, libGL.so.1, libGL.so.1.7.0; not libGLU.so or libGLESv2.so
        const char* rest = base + n;
        bool version = true;
        for (const char* p = rest; *p; ++p) version = version && (*p == '.' || (*p >= '0' && *p <= '9'));
        if (version && (*rest == '\0' || *rest == '.')) return static_cast<Library>(k);
    }
    return Library::Count;
}

void setCurrentPlatform(Platform p) { tPlatform = p; }
Platform currentPlatform() { return tPlatform; }

void* realDlopen(const char* fileName, int flags) {
    static const DlopenFn real = [] {
        // NOTE: by version, from the whole process: glibc's dlvsym never answers an unversioned
        // definition (glshim's own dlopen), and RTLD_NEXT would miss libc where glshim is loaded
        // after it (the drop-in directory). glibc 2.34 moved dlopen into libc under a new version.
        auto f = reinterpret_cast<DlopenFn>(dlvsym(RTLD_DEFAULT, "dlopen", "GLIBC_2.34"));
        if (!f) f = reinterpret_cast<DlopenFn>(dlvsym(RTLD_DEFAULT, "dlopen", "GLIBC_2.2.5"));
        return f;
    }();
    return real ? real(fileName, flags) : nullptr;
}

void noteProgramHandle(Library lib, void* handle) {
    if (lib == Library::Count || !handle) return;
    void* expected = nullptr;
    handles().program[static_cast<int>(lib)].compare_exchange_strong(expected, handle);
}

void* systemLibrary(Library lib) {
    Handles& h = handles();
    const int k = static_cast<int>(lib);
    if (void* p = h.system[k].load(std::memory_order_acquire)) return p;
    std::lock_guard<std::recursive_mutex> lock(h.mutex);
    if (void* p = h.system[k].load(std::memory_order_acquire)) return p;
    if (h.tried[k]) return nullptr;
    h.tried[k] = true;
    void* p = loadSystem(lib);
    if (!p) {
        std::fprintf(stderr,
                     "glshim: error: %s is needed and was not found (not linked, not loaded, not in the "
                     "loader's search path): GL calls that need it do nothing\n",
                     sonameOf(lib));
        return nullptr;
    }
    h.system[k].store(p, std::memory_order_release);
    return p;
}

namespace {

// The libraries a name belongs to, in the order they are asked.
int librariesFor(const char* name, std::array<Library, 4>& out) {
    int n = 0;
    if (std::strncmp(name, "OSMesa", 6) == 0) {
        out[n++] = Library::OSMesa;
    } else if (std::strncmp(name, "glX", 3) == 0) {
        out[n++] = Library::GL;
        out[n++] = Library::GLX;
    } else if (std::strncmp(name, "egl", 3) == 0) {
        out[n++] = Library::EGL;
    } else {
        switch (currentPlatform()) {
            case Platform::OSMesa: out[n++] = Library::OSMesa; break;
            case Platform::EGL: out[n++] = Library::OpenGL; out[n++] = Library::GL; break;
            default: out[n++] = Library::GL; out[n++] = Library::OpenGL; break;
        }
        if (currentPlatform() != Platform::OSMesa) out[n++] = Library::OSMesa;
    }
    return n;
}

void* symbolOf(void* handle, const char* name) {
    if (!handle) return nullptr;
    void* p = dlsym(handle, name);
    if (!p) return nullptr;
    // A program handle may be glshim's own (it dlopened glshim as the library): never itself.
    Dl_info info{};
    static const std::string self = realPathOf(selfPath());
    if (dladdr(p, &info) && info.dli_fname && realPathOf(info.dli_fname) == self) return nullptr;
    return p;
}

}  // namespace

void* loadedSymbol(const char* name) {
    std::array<Library, 4> libs{};
    const int n = librariesFor(name, libs);
    Handles& h = handles();
    for (int i = 0; i < n; ++i) {
        const int k = static_cast<int>(libs[static_cast<std::size_t>(i)]);
        if (void* p = symbolOf(h.program[k].load(std::memory_order_acquire), name)) return p;
        if (void* p = symbolOf(h.system[k].load(std::memory_order_acquire), name)) return p;
    }
    return nullptr;
}

void* librarySymbol(const char* name) {
    if (void* p = loadedSymbol(name)) return p;
    std::array<Library, 4> libs{};
    const int n = librariesFor(name, libs);
    Handles& h = handles();
    for (int i = 0; i < n; ++i) {
        const Library lib = libs[static_cast<std::size_t>(i)];
        // A program that uses OSMesa names it; GL names take the platform's library, loaded if
        // missing, and fall back on OSMesa only where it is in the process already.
        if (lib == Library::OSMesa && std::strncmp(name, "OSMesa", 6) != 0 && currentPlatform() != Platform::OSMesa &&
            !h.program[static_cast<int>(lib)].load() && !h.system[static_cast<int>(lib)].load())
            continue;
        if (void* p = symbolOf(systemLibrary(lib), name)) return p;
    }
    return nullptr;
}

const char* selfPath() {
    static const std::string path = [] {
        Dl_info info{};
        if (dladdr(reinterpret_cast<void*>(&selfPath), &info) && info.dli_fname) return std::string(info.dli_fname);
        return std::string();
    }();
    return path.c_str();
}

}  // namespace glshim::forward
