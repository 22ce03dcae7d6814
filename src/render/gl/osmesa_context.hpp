#pragma once
/// One OSMesa OpenGL 4.5 core context (internal; keeps <GL/osmesa.h> out of other files).
/// libOSMesa is not linked: the first context loads it with dlopen (its soname, or the file
/// named by $HEXAGLIDE_OSMESA), so that a run that draws nothing never loads Mesa and LLVM.
#include <vector>

namespace hexaglide::render::detail {

class OsMesaContext {
 public:
  /// Throws RenderError when libOSMesa cannot be loaded (missing, or not an OSMesa library:
  /// the message names the file) or cannot make an OpenGL 4.5 core context.
  OsMesaContext();
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  /// Makes the context current on the calling thread. Throws RenderError on failure.
  void make_current();
  /// Releases it from the calling thread.
  void release();
  /// The address of a GL function, or null.
  void* proc(const char* name) const;

 private:
  void* context_ = nullptr;
  // The context's own framebuffer is never drawn to (pictures go to FBOs): a small one.
  std::vector<unsigned char> buffer_;
};

}  // namespace hexaglide::render::detail
