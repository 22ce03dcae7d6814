#include "osmesa_context.hpp"

#include <GL/osmesa.h>

#include "hexaglide/render/renderer.hpp"

namespace hexaglide::render::detail {

namespace {
constexpr int kBufferSize = 16;
}

OsMesaContext::OsMesaContext() : buffer_(kBufferSize * kBufferSize * 4) {
  const int attributes[] = {OSMESA_FORMAT,         OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,     0,
                            OSMESA_STENCIL_BITS,   0,
                            OSMESA_ACCUM_BITS,     0,
                            OSMESA_PROFILE,        OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, 4,
                            OSMESA_CONTEXT_MINOR_VERSION, 5,
                            0};
  context_ = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context_ == nullptr)
    throw RenderError("OSMesa could not create an OpenGL 4.5 core context (Mesa's llvmpipe driver is needed)");
}

OsMesaContext::~OsMesaContext() {
  if (context_ != nullptr) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

void OsMesaContext::make_current() {
  if (OSMesaGetCurrentContext() == static_cast<OSMesaContext>(context_)) return;
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE, kBufferSize,
                         kBufferSize))
    throw RenderError("OSMesa could not make its OpenGL context current");
}

void OsMesaContext::release() {
  if (OSMesaGetCurrentContext() == static_cast<OSMesaContext>(context_))
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
}

void* OsMesaContext::proc(const char* name) const {
  return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
}

}  // namespace hexaglide::render::detail
