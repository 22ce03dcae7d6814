#include "gl/osmesa_context.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <string>
#include <type_traits>

#include <GL/osmesa.h>

#include "gl/huge_page_heap.hpp"
#include "hexaglide/render/renderer.hpp"

namespace hexaglide::render::detail {

namespace {

constexpr int kBufferSize = 16;

/// The OSMesa entry points, looked up in the library loaded by osmesa_library(). The types
/// come from <GL/osmesa.h>; nothing links against libOSMesa, so that a run that draws nothing
/// never loads it (with LLVM behind it, about 50 MB and 50 ms of start-up).
struct OsMesaLibrary {
  decltype(&OSMesaCreateContextAttribs) create_context_attribs = nullptr;
  decltype(&OSMesaDestroyContext) destroy_context = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaGetCurrentContext) get_current_context = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc_address = nullptr;
};

/// The file to load: $HEXAGLIDE_OSMESA when set (a path or a soname, for a Mesa of one's own
/// or to test what happens without one), else the soname found at build time.
std::string library_name(bool& from_environment) {
  const char* chosen = std::getenv("HEXAGLIDE_OSMESA");
  from_environment = chosen != nullptr && *chosen != '\0';
  return from_environment ? std::string(chosen) : std::string(HEXAGLIDE_OSMESA_SONAME);
}

OsMesaLibrary load_library() {
  bool from_environment = false;
  const std::string name = library_name(from_environment);
  const std::string described = name + (from_environment ? " (from HEXAGLIDE_OSMESA)" : " (Debian package libosmesa6)");
  // RTLD_LOCAL: Mesa's and LLVM's symbols stay out of the global namespace.
  void* handle = ::dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = ::dlerror();
    throw RenderError("cannot load the off-screen OpenGL library " + described + ": " +
                      (why != nullptr ? why : "unknown error"));
  }
  OsMesaLibrary lib;
  const auto find = [&](auto& entry, const char* symbol) {
    entry = reinterpret_cast<std::remove_reference_t<decltype(entry)>>(::dlsym(handle, symbol));
    if (entry == nullptr) {
      ::dlclose(handle);
      throw RenderError(described + " is not an OSMesa library: it has no " + symbol);
    }
  };
  find(lib.create_context_attribs, "OSMesaCreateContextAttribs");
  find(lib.destroy_context, "OSMesaDestroyContext");
  find(lib.make_current, "OSMesaMakeCurrent");
  find(lib.get_current_context, "OSMesaGetCurrentContext");
  find(lib.get_proc_address, "OSMesaGetProcAddress");
  // Never unloaded: Mesa keeps driver threads and exit handlers of its own.
  return lib;
}

/// The library, loaded by the first context of the process (thread-safe). A failure throws
/// RenderError and is tried again by the next context.
const OsMesaLibrary& osmesa_library() {
  static const OsMesaLibrary lib = load_library();
  return lib;
}

}  // namespace

OsMesaContext::OsMesaContext() : buffer_(kBufferSize * kBufferSize * 4) {
  use_huge_page_heap();  // before Mesa allocates its buffers
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            4,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            5,
                            0};
  context_ = osmesa_library().create_context_attribs(attributes, nullptr);
  if (context_ == nullptr)
    throw RenderError("OSMesa could not create an OpenGL 4.5 core context (Mesa's llvmpipe driver is needed)");
}

OsMesaContext::~OsMesaContext() {
  if (context_ != nullptr) osmesa_library().destroy_context(static_cast<OSMesaContext>(context_));
}

void OsMesaContext::make_current() {
  const OsMesaLibrary& lib = osmesa_library();
  if (lib.get_current_context() == static_cast<OSMesaContext>(context_)) return;
  if (!lib.make_current(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE, kBufferSize,
                        kBufferSize))
    throw RenderError("OSMesa could not make its OpenGL context current");
}

void OsMesaContext::release() {
  const OsMesaLibrary& lib = osmesa_library();
  if (lib.get_current_context() == static_cast<OSMesaContext>(context_))
    lib.make_current(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
}

void* OsMesaContext::proc(const char* name) const {
  return reinterpret_cast<void*>(osmesa_library().get_proc_address(name));
}

}  // namespace hexaglide::render::detail
