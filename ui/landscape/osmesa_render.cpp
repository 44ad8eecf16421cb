// SPDX-License-Identifier: GPL-3.0-or-later
#include "osmesa_render.hpp"

#include "gl_functions.hpp"
#include "landscape_labels.hpp"
#include "landscape_renderer.hpp"
#include "surface_mesh.hpp"

#include <QtCore/QCoreApplication>
#include <QtGui/QGuiApplication>
#include <QtGui/QOpenGLContext>
#include <QtGui/QPainter>

// After the Qt headers: osmesa.h pulls in the system GL headers.
#include <GL/osmesa.h>

#include <dlfcn.h>

#include <algorithm>
#include <cstring>
#include <exception>
#include <mutex>
#include <new>
#include <sstream>
#include <vector>

namespace resetlab::ui {

namespace {

std::mutex& osmesaMutex() {
  static std::mutex mutex;
  return mutex;
}

// libOSMesa is opened on first use rather than linked: it pulls in LLVM, whose start-up cost
// (tens of milliseconds) every run of the program would otherwise pay, report or not.
struct OsmesaLibrary {
  decltype(&::OSMesaCreateContextExt) createContextExt = nullptr;
  decltype(&::OSMesaMakeCurrent) makeCurrent = nullptr;
  decltype(&::OSMesaDestroyContext) destroyContext = nullptr;
  decltype(&::OSMesaGetProcAddress) getProcAddress = nullptr;
  std::string error;

  bool ok() const { return error.empty(); }
};

template <typename F>
F symbol(void* handle, const char* name, std::string& error) {
  void* address = dlsym(handle, name);
  if (address == nullptr && error.empty()) error = std::string("libOSMesa has no symbol ") + name;
  F f = nullptr;
  static_assert(sizeof f == sizeof address);
  std::memcpy(&f, &address, sizeof f);  // POSIX guarantees object and function pointers convert
  return f;
}

const OsmesaLibrary& osmesa() {
  static const OsmesaLibrary library = [] {
    OsmesaLibrary lib;
    void* handle = dlopen(RESETLAB_OSMESA_SONAME, RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) handle = dlopen("libOSMesa.so", RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* why = dlerror();
      lib.error = std::string("cannot load " RESETLAB_OSMESA_SONAME " (install libosmesa6): ") + (why ? why : "");
      return lib;
    }
    lib.createContextExt = symbol<decltype(lib.createContextExt)>(handle, "OSMesaCreateContextExt", lib.error);
    lib.makeCurrent = symbol<decltype(lib.makeCurrent)>(handle, "OSMesaMakeCurrent", lib.error);
    lib.destroyContext = symbol<decltype(lib.destroyContext)>(handle, "OSMesaDestroyContext", lib.error);
    lib.getProcAddress = symbol<decltype(lib.getProcAddress)>(handle, "OSMesaGetProcAddress", lib.error);
    return lib;  // the handle stays open for the life of the process
  }();
  return library;
}

gl::Proc osmesaLoader(const char* name) { return osmesa().getProcAddress(name); }

// Releases the Qt context current on this thread, if any, and makes it current again on exit.
class QtContextPause {
public:
  QtContextPause() : context_(QOpenGLContext::currentContext()) {
    if (context_ != nullptr) {
      surface_ = context_->surface();
      context_->doneCurrent();
    }
  }
  ~QtContextPause() {
    if (context_ != nullptr && surface_ != nullptr) {
      context_->makeCurrent(surface_);
    }
  }
  QtContextPause(const QtContextPause&) = delete;
  QtContextPause& operator=(const QtContextPause&) = delete;

private:
  QOpenGLContext* context_;
  QSurface* surface_ = nullptr;
};

// An OSMesa RGBA context with a 24-bit depth buffer, current on a private colour buffer.
class OsmesaSession {
public:
  OsmesaSession(int width, int height)
      : buffer_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4U) {
    if (!osmesa().ok()) {
      error_ = osmesa().error;
      return;
    }
    context_ = osmesa().createContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (context_ == nullptr) {
      error_ = "OSMesa could not create an RGBA context with a 24-bit depth buffer";
      return;
    }
    if (osmesa().makeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height) == 0) {
      error_ = "OSMesa could not make its context current";
      return;
    }
    current_ = true;
  }
  ~OsmesaSession() {
    if (current_) {
      osmesa().makeCurrent(nullptr, nullptr, 0, 0, 0);
    }
    if (context_ != nullptr) {
      osmesa().destroyContext(context_);
    }
  }
  OsmesaSession(const OsmesaSession&) = delete;
  OsmesaSession& operator=(const OsmesaSession&) = delete;

  bool ok() const { return current_; }
  const std::string& error() const { return error_; }

private:
  std::vector<unsigned char> buffer_;
  OSMesaContext context_ = nullptr;
  bool current_ = false;
  std::string error_;
};

bool fail(std::string* error, const std::string& message) {
  if (error != nullptr) {
    *error = message;
  }
  return false;
}

// Draws the mesh into a fresh OSMesa context and reads it back, top row first.
bool renderWithOsmesa(SurfaceMesh mesh, const Camera& camera, int width, int height,
                      double pixelScale, QImage& image, std::string* error) {
  const QtContextPause pause;
  const OsmesaSession session(width, height);
  if (!session.ok()) {
    return fail(error, session.error());
  }
  gl::Functions table;
  std::string message;
  if (!gl::loadFunctions(table, &osmesaLoader, &message)) {
    return fail(error, "OSMesa: " + message);
  }
  LandscapeRenderer renderer(table);
  bool ok = renderer.initialize(&message) && renderer.setMesh(std::move(mesh), &message) &&
            renderer.render(camera, width, height, pixelScale, &message);
  if (ok) {
    const auto rowBytes = static_cast<std::size_t>(width) * 4U;
    std::vector<unsigned char> pixels(rowBytes * static_cast<std::size_t>(height));
    table.Finish();
    table.PixelStorei(gl::kPackAlignment, 1);
    table.ReadPixels(0, 0, width, height, gl::kRgba, gl::kUnsignedByte, pixels.data());
    if (table.GetError() != gl::kNoError) {
      ok = false;
      message = "OpenGL could not read the landscape image back";
    } else {
      image = QImage(width, height, QImage::Format_RGBA8888);
      if (image.isNull()) {
        ok = false;
        message = "not enough memory for the landscape image";
      } else {
        for (int row = 0; row < height; ++row) {  // GL rows run bottom-up
          std::memcpy(image.scanLine(row),
                      pixels.data() + static_cast<std::size_t>(height - 1 - row) * rowBytes,
                      rowBytes);
        }
      }
    }
  }
  renderer.release();
  return ok || fail(error, message);
}

}  // namespace

QImage renderLandscapeOffscreen(const LandscapeGrid& grid, const Camera& camera, int width,
                                int height, std::string* error, const OffscreenOptions& options) {
  try {
    if (width < 1 || height < 1 || width > kMaxOffscreenSize || height > kMaxOffscreenSize) {
      std::ostringstream message;
      message << "landscape image size must be within 1 x 1 and " << kMaxOffscreenSize << " x "
              << kMaxOffscreenSize << " pixels, got " << width << " x " << height;
      fail(error, message.str());
      return {};
    }
    std::string message;
    if (!validateLandscapeGrid(grid, &message)) {
      fail(error, message);
      return {};
    }
    SurfaceMesh mesh = buildSurfaceMesh(grid);
    int factor = std::max(options.supersample, 1);
    while (factor > 1 && (width * factor > kMaxOffscreenSize || height * factor > kMaxOffscreenSize)) {
      --factor;
    }
    QImage image;
    {
      const std::lock_guard<std::mutex> lock(osmesaMutex());
      if (!renderWithOsmesa(mesh, camera, width * factor, height * factor,
                            static_cast<double>(factor), image, error)) {
        return {};
      }
    }
    if (factor > 1) {
      image = image.scaled(width, height, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
    }
    if (options.labels && qobject_cast<QGuiApplication*>(QCoreApplication::instance()) != nullptr) {
      QPainter painter(&image);
      paintLandscapeLabels(painter, mesh, camera, image.size());
    }
    return image;
  } catch (const std::bad_alloc&) {
    fail(error, "not enough memory to render the landscape");
  } catch (const std::exception& e) {
    fail(error, e.what());
  }
  return {};
}

}  // namespace resetlab::ui
