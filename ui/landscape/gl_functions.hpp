// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file gl_functions.hpp
/// The OpenGL 2.1 entry points the landscape renderer uses, as a table of function pointers.
///
/// Every GL call of the renderer goes through this table, never through the plain `gl*`
/// symbols: in a process that links Qt those resolve to the GL dispatch library and draw nothing
/// into an OSMesa context. The table is filled from OSMesaGetProcAddress for off-screen rendering
/// and from QOpenGLContext::getProcAddress for the widget. This header includes no GL header, so
/// code that uses it cannot call a plain `gl*` function by accident.
#include <cstddef>
#include <string>

#if defined(_WIN32)
#define RESETLAB_GL_APIENTRY __stdcall
#else
#define RESETLAB_GL_APIENTRY
#endif

namespace resetlab::ui::gl {

using Enum = unsigned int;
using Uint = unsigned int;
using Int = int;
using Sizei = int;
using Float = float;
using Bitfield = unsigned int;
using Boolean = unsigned char;
using Char = char;
using Sizeiptr = std::ptrdiff_t;
using Ubyte = unsigned char;

inline constexpr Bitfield kColorBufferBit = 0x4000;
inline constexpr Bitfield kDepthBufferBit = 0x0100;
inline constexpr Enum kDepthTest = 0x0B71;
inline constexpr Enum kCullFace = 0x0B44;
inline constexpr Enum kBlend = 0x0BE2;
inline constexpr Enum kScissorTest = 0x0C11;
inline constexpr Enum kStencilTest = 0x0B90;
inline constexpr Enum kLequal = 0x0203;
inline constexpr Enum kVertexShader = 0x8B31;
inline constexpr Enum kFragmentShader = 0x8B30;
inline constexpr Enum kCompileStatus = 0x8B81;
inline constexpr Enum kLinkStatus = 0x8B82;
inline constexpr Enum kInfoLogLength = 0x8B84;
inline constexpr Enum kArrayBuffer = 0x8892;
inline constexpr Enum kStaticDraw = 0x88E4;
inline constexpr Enum kFloat = 0x1406;
inline constexpr Enum kUnsignedByte = 0x1401;
inline constexpr Enum kRgba = 0x1908;
inline constexpr Enum kTriangles = 0x0004;
inline constexpr Enum kLines = 0x0001;
inline constexpr Enum kPackAlignment = 0x0D05;
inline constexpr Enum kRenderer = 0x1F01;
inline constexpr Enum kVersion = 0x1F02;
inline constexpr Enum kNoError = 0;
inline constexpr Boolean kFalse = 0;

/// What a loader returns: any function pointer, cast to the right type by the table.
using Proc = void (*)();
/// Looks up one entry point by name ("glViewport"); returns null if it is not available.
using Loader = Proc (*)(const char* name);

/// The entry points, named as in GL without the `gl` prefix.
struct Functions {
  void(RESETLAB_GL_APIENTRY* Viewport)(Int, Int, Sizei, Sizei) = nullptr;
  void(RESETLAB_GL_APIENTRY* ClearColor)(Float, Float, Float, Float) = nullptr;
  void(RESETLAB_GL_APIENTRY* Clear)(Bitfield) = nullptr;
  void(RESETLAB_GL_APIENTRY* Enable)(Enum) = nullptr;
  void(RESETLAB_GL_APIENTRY* Disable)(Enum) = nullptr;
  void(RESETLAB_GL_APIENTRY* DepthFunc)(Enum) = nullptr;
  void(RESETLAB_GL_APIENTRY* DepthMask)(Boolean) = nullptr;
  void(RESETLAB_GL_APIENTRY* LineWidth)(Float) = nullptr;
  void(RESETLAB_GL_APIENTRY* Finish)() = nullptr;
  void(RESETLAB_GL_APIENTRY* PixelStorei)(Enum, Int) = nullptr;
  void(RESETLAB_GL_APIENTRY* ReadPixels)(Int, Int, Sizei, Sizei, Enum, Enum, void*) = nullptr;
  Enum(RESETLAB_GL_APIENTRY* GetError)() = nullptr;
  const Ubyte*(RESETLAB_GL_APIENTRY* GetString)(Enum) = nullptr;
  Uint(RESETLAB_GL_APIENTRY* CreateShader)(Enum) = nullptr;
  void(RESETLAB_GL_APIENTRY* ShaderSource)(Uint, Sizei, const Char* const*, const Int*) = nullptr;
  void(RESETLAB_GL_APIENTRY* CompileShader)(Uint) = nullptr;
  void(RESETLAB_GL_APIENTRY* GetShaderiv)(Uint, Enum, Int*) = nullptr;
  void(RESETLAB_GL_APIENTRY* GetShaderInfoLog)(Uint, Sizei, Sizei*, Char*) = nullptr;
  void(RESETLAB_GL_APIENTRY* DeleteShader)(Uint) = nullptr;
  Uint(RESETLAB_GL_APIENTRY* CreateProgram)() = nullptr;
  void(RESETLAB_GL_APIENTRY* AttachShader)(Uint, Uint) = nullptr;
  void(RESETLAB_GL_APIENTRY* BindAttribLocation)(Uint, Uint, const Char*) = nullptr;
  void(RESETLAB_GL_APIENTRY* LinkProgram)(Uint) = nullptr;
  void(RESETLAB_GL_APIENTRY* GetProgramiv)(Uint, Enum, Int*) = nullptr;
  void(RESETLAB_GL_APIENTRY* GetProgramInfoLog)(Uint, Sizei, Sizei*, Char*) = nullptr;
  void(RESETLAB_GL_APIENTRY* UseProgram)(Uint) = nullptr;
  void(RESETLAB_GL_APIENTRY* DeleteProgram)(Uint) = nullptr;
  Int(RESETLAB_GL_APIENTRY* GetUniformLocation)(Uint, const Char*) = nullptr;
  void(RESETLAB_GL_APIENTRY* UniformMatrix4fv)(Int, Sizei, Boolean, const Float*) = nullptr;
  void(RESETLAB_GL_APIENTRY* Uniform3f)(Int, Float, Float, Float) = nullptr;
  void(RESETLAB_GL_APIENTRY* Uniform1f)(Int, Float) = nullptr;
  void(RESETLAB_GL_APIENTRY* GenBuffers)(Sizei, Uint*) = nullptr;
  void(RESETLAB_GL_APIENTRY* BindBuffer)(Enum, Uint) = nullptr;
  void(RESETLAB_GL_APIENTRY* BufferData)(Enum, Sizeiptr, const void*, Enum) = nullptr;
  void(RESETLAB_GL_APIENTRY* DeleteBuffers)(Sizei, const Uint*) = nullptr;
  void(RESETLAB_GL_APIENTRY* VertexAttribPointer)(Uint, Int, Enum, Boolean, Sizei,
                                                  const void*) = nullptr;
  void(RESETLAB_GL_APIENTRY* EnableVertexAttribArray)(Uint) = nullptr;
  void(RESETLAB_GL_APIENTRY* DisableVertexAttribArray)(Uint) = nullptr;
  void(RESETLAB_GL_APIENTRY* DrawArrays)(Enum, Int, Sizei) = nullptr;
};

/// Fills @p table from @p loader. Returns false if the loader is null or any entry point is
/// missing; then @p error (if not null) lists the missing names.
bool loadFunctions(Functions& table, Loader loader, std::string* error);

}  // namespace resetlab::ui::gl
