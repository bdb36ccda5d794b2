// The GL libraries below glshim: those the program dlopened, and the system's own, which glshim
// loads itself by their real paths when nothing else provides a name (drop-in use, --as-needed).
#pragma once

namespace glshim::forward {

// The libraries glshim stands in for, by soname.
enum class Library : int { GL, OpenGL, GLX, EGL, OSMesa, Count };

const char* sonameOf(Library lib);
// The library a dlopen'ed file name stands for (any soname version, the unversioned name, a
// path ending in one), or Library::Count for another file.
Library libraryOfFileName(const char* fileName);

// The window system that made the calling thread's current context current (GL names resolve in
// its library first).
enum class Platform : int { None, OSMesa, GLX, EGL };
void setCurrentPlatform(Platform p);
Platform currentPlatform();

// dlopen and dlsym as glibc defines them, never glshim's own dlopen (api/interpose.cpp).
void* realDlopen(const char* fileName, int flags);

// A handle of the real library the program dlopened (glshim handed it glshim's own handle).
void noteProgramHandle(Library lib, void* handle);

// The system's library: the one already in the process, or loaded by its real path (never
// glshim itself, whatever LD_LIBRARY_PATH holds); nullptr, with one error on stderr naming it,
// if the system has none.
void* systemLibrary(Library lib);

// `name` from the GL libraries already in the process (no loading), or nullptr.
void* loadedSymbol(const char* name);
// `name` from the libraries its prefix belongs to (gl* by the current platform), loading the
// system library if no library of the process defines it; nullptr if none does.
void* librarySymbol(const char* name);

// glshim's own file, as the dynamic loader sees it.
const char* selfPath();

}  // namespace glshim::forward
