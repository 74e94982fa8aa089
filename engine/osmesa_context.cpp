// OSMesa backend of OffscreenContext. libOSMesa is opened with dlopen(RTLD_LOCAL), so its exported gl* symbols
// never enter the process's global namespace: the window's libGL and OSMesa cannot steal each other's calls.
#include <dlfcn.h>

#include <vector>

#include "engine/offscreen_context.h"

namespace ql {
namespace {

// ABI constants of GL/osmesa.h (that header drags in GL/gl.h, which must not meet glcorearb.h here).
constexpr int kOsmesaRgba = 0x1908; // GL_RGBA
constexpr int kOsmesaFormat = 0x22, kOsmesaDepthBits = 0x30, kOsmesaStencilBits = 0x31, kOsmesaProfile = 0x33;
constexpr int kOsmesaCoreProfile = 0x34, kOsmesaMajor = 0x36, kOsmesaMinor = 0x37;

using OSMesaContextHandle = void*;
using CreateAttribsFn = OSMesaContextHandle (*)(const int* attribList, OSMesaContextHandle sharelist);
using MakeCurrentFn = unsigned char (*)(OSMesaContextHandle, void* buffer, unsigned type, int width, int height);
using DestroyFn = void (*)(OSMesaContextHandle);
using GetProcFn = void* (*)(const char* name);

struct OsmesaLibrary {
  void* handle = nullptr;
  CreateAttribsFn createAttribs = nullptr;
  MakeCurrentFn makeCurrent = nullptr;
  DestroyFn destroy = nullptr;
  GetProcFn getProc = nullptr;
};

// Opens libOSMesa once per process (never closed: Mesa keeps global state alive until exit).
const OsmesaLibrary* osmesaLibrary(std::string* error) {
  static OsmesaLibrary lib;
  static bool tried = false;
  static std::string failure;
  if (!tried) {
    tried = true;
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"}) {
      lib.handle = dlopen(name, RTLD_NOW | RTLD_LOCAL);
      if (lib.handle) break;
    }
    if (!lib.handle) {
      failure = "cannot load libOSMesa (install libosmesa6)";
    } else {
      lib.createAttribs = reinterpret_cast<CreateAttribsFn>(dlsym(lib.handle, "OSMesaCreateContextAttribs"));
      lib.makeCurrent = reinterpret_cast<MakeCurrentFn>(dlsym(lib.handle, "OSMesaMakeCurrent"));
      lib.destroy = reinterpret_cast<DestroyFn>(dlsym(lib.handle, "OSMesaDestroyContext"));
      lib.getProc = reinterpret_cast<GetProcFn>(dlsym(lib.handle, "OSMesaGetProcAddress"));
      if (!lib.createAttribs || !lib.makeCurrent || !lib.destroy || !lib.getProc)
        failure = "libOSMesa lacks OSMesaCreateContextAttribs (Mesa too old)";
    }
  }
  if (!failure.empty()) {
    if (error) *error = failure;
    return nullptr;
  }
  return &lib;
}

const OsmesaLibrary* g_loaderLibrary = nullptr; // the library the static loader below resolves through

void* osmesaLoader(const char* name) {
  return g_loaderLibrary ? g_loaderLibrary->getProc(name) : nullptr;
}

class OsmesaContext final : public OffscreenContext {
public:
  OsmesaContext(const OsmesaLibrary* lib, OSMesaContextHandle ctx) : lib_(lib), ctx_(ctx), buffer_(4 * 4 * 4) {}
  ~OsmesaContext() override { lib_->destroy(ctx_); }
  bool makeCurrent() override { return lib_->makeCurrent(ctx_, buffer_.data(), 0x1401 /*GL_UNSIGNED_BYTE*/, 4, 4); }
  GlProcLoader procLoader() const override { return &osmesaLoader; }
  std::string backendName() const override { return "osmesa"; }

private:
  const OsmesaLibrary* lib_;
  OSMesaContextHandle ctx_;
  std::vector<unsigned char> buffer_; // the context's own 4x4 buffer, unused: drawing goes into FBOs
};

std::unique_ptr<OffscreenContext> createOsmesa(std::string* error) {
  const OsmesaLibrary* lib = osmesaLibrary(error);
  if (!lib) return nullptr;
  const int attribs[] = {kOsmesaFormat,
                         kOsmesaRgba,
                         kOsmesaDepthBits,
                         24,
                         kOsmesaStencilBits,
                         8,
                         kOsmesaProfile,
                         kOsmesaCoreProfile,
                         kOsmesaMajor,
                         3,
                         kOsmesaMinor,
                         3,
                         0};
  OSMesaContextHandle ctx = lib->createAttribs(attribs, nullptr);
  if (!ctx) {
    if (error) *error = "OSMesa could not create an OpenGL 3.3 core context";
    return nullptr;
  }
  g_loaderLibrary = lib;
  auto context = std::make_unique<OsmesaContext>(lib, ctx);
  if (!context->makeCurrent()) {
    if (error) *error = "OSMesaMakeCurrent failed";
    return nullptr;
  }
  return context;
}

} // namespace

std::unique_ptr<OffscreenContext> createOffscreenContext(const std::string& backend, std::string* error) {
  if (backend == "osmesa" || backend == "auto") return createOsmesa(error);
  if (error) *error = "unknown offscreen backend '" + backend + "' (expected " + offscreenBackendNames() + ")";
  return nullptr;
}

} // namespace ql
