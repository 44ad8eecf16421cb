// SPDX-License-Identifier: GPL-3.0-or-later
#include "landscape_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <sstream>
#include <utility>
#include <vector>

namespace resetlab::ui {

namespace {

// Attribute locations, bound before linking (location 0 must be the position in GL 2.1).
constexpr gl::Uint kPosition = 0;
constexpr gl::Uint kSecond = 1;  // normal (lit) or colour (unlit)
constexpr gl::Uint kThird = 2;   // colour (lit)

constexpr const char* kLitVertex = R"(#version 120
uniform mat4 u_mvp;
uniform mat4 u_modelView;
attribute vec3 a_position;
attribute vec3 a_normal;
attribute vec3 a_colour;
varying vec3 v_normal;
varying vec3 v_colour;
void main() {
  v_normal = mat3(u_modelView) * a_normal;
  v_colour = a_colour;
  gl_Position = u_mvp * vec4(a_position, 1.0);
}
)";

// Ambient + Lambert, two-sided (the surface may be seen from below).
constexpr const char* kLitFragment = R"(#version 120
uniform vec3 u_lightDirection;
uniform float u_ambient;
varying vec3 v_normal;
varying vec3 v_colour;
void main() {
  float diffuse = abs(dot(normalize(v_normal), u_lightDirection));
  gl_FragColor = vec4(v_colour * (u_ambient + (1.0 - u_ambient) * diffuse), 1.0);
}
)";

constexpr const char* kUnlitVertex = R"(#version 120
uniform mat4 u_mvp;
attribute vec3 a_position;
attribute vec3 a_colour;
varying vec3 v_colour;
void main() {
  v_colour = a_colour;
  gl_Position = u_mvp * vec4(a_position, 1.0);
}
)";

constexpr const char* kUnlitFragment = R"(#version 120
varying vec3 v_colour;
void main() {
  gl_FragColor = vec4(v_colour, 1.0);
}
)";

// Light from the upper left behind the viewer, in eye space.
constexpr float kLightX = -0.5F;
constexpr float kLightY = 0.7F;
constexpr float kLightZ = 0.5F;
constexpr float kAmbient = 0.25F;

std::array<float, 16> toFloat(const Mat4& m) {
  std::array<float, 16> out{};
  std::transform(m.begin(), m.end(), out.begin(), [](double v) { return static_cast<float>(v); });
  return out;
}

const void* byteOffset(std::size_t floats) {
  // GL 2.1 takes buffer offsets as pointers.
  return reinterpret_cast<const void*>(floats * sizeof(float));  // NOLINT(performance-no-int-to-ptr)
}

std::string shaderLog(const gl::Functions& gl, gl::Uint shader) {
  gl::Int length = 0;
  gl.GetShaderiv(shader, gl::kInfoLogLength, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  gl.GetShaderInfoLog(shader, static_cast<gl::Sizei>(log.size()), nullptr, log.data());
  return log.c_str();
}

std::string programLog(const gl::Functions& gl, gl::Uint program) {
  gl::Int length = 0;
  gl.GetProgramiv(program, gl::kInfoLogLength, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  gl.GetProgramInfoLog(program, static_cast<gl::Sizei>(log.size()), nullptr, log.data());
  return log.c_str();
}

gl::Uint compileShader(const gl::Functions& gl, gl::Enum kind, const char* source,
                       std::string* error) {
  const gl::Uint shader = gl.CreateShader(kind);
  if (shader == 0) {
    *error = "OpenGL could not create a shader";
    return 0;
  }
  gl.ShaderSource(shader, 1, &source, nullptr);
  gl.CompileShader(shader);
  gl::Int ok = 0;
  gl.GetShaderiv(shader, gl::kCompileStatus, &ok);
  if (ok == 0) {
    *error = "landscape shader does not compile: " + shaderLog(gl, shader);
    gl.DeleteShader(shader);
    return 0;
  }
  return shader;
}

struct AttributeName {
  gl::Uint location;
  const char* name;
};

gl::Uint linkProgram(const gl::Functions& gl, const char* vertex, const char* fragment,
                     std::initializer_list<AttributeName> attributes, std::string* error) {
  const gl::Uint vs = compileShader(gl, gl::kVertexShader, vertex, error);
  if (vs == 0) {
    return 0;
  }
  const gl::Uint fs = compileShader(gl, gl::kFragmentShader, fragment, error);
  if (fs == 0) {
    gl.DeleteShader(vs);
    return 0;
  }
  const gl::Uint program = gl.CreateProgram();
  if (program != 0) {
    gl.AttachShader(program, vs);
    gl.AttachShader(program, fs);
    for (const AttributeName& a : attributes) {
      gl.BindAttribLocation(program, a.location, a.name);
    }
    gl.LinkProgram(program);
  }
  // The program keeps the shaders alive while it needs them.
  gl.DeleteShader(vs);
  gl.DeleteShader(fs);
  if (program == 0) {
    *error = "OpenGL could not create a shader program";
    return 0;
  }
  gl::Int ok = 0;
  gl.GetProgramiv(program, gl::kLinkStatus, &ok);
  if (ok == 0) {
    *error = "landscape shader program does not link: " + programLog(gl, program);
    gl.DeleteProgram(program);
    return 0;
  }
  return program;
}

}  // namespace

LandscapeRenderer::LandscapeRenderer(const gl::Functions& gl) : gl_(gl) {}

LandscapeRenderer::~LandscapeRenderer() = default;

bool LandscapeRenderer::initialize(std::string* error) {
  std::string message;
  if (initialized_) {
    return true;
  }
  if (gl_.Viewport == nullptr) {
    message = "OpenGL functions are not loaded";
  } else {
    litProgram_ = linkProgram(gl_, kLitVertex, kLitFragment,
                              {{kPosition, "a_position"}, {kSecond, "a_normal"}, {kThird, "a_colour"}},
                              &message);
    if (litProgram_ != 0) {
      unlitProgram_ = linkProgram(gl_, kUnlitVertex, kUnlitFragment,
                                  {{kPosition, "a_position"}, {kSecond, "a_colour"}}, &message);
    }
  }
  if (litProgram_ == 0 || unlitProgram_ == 0) {
    release();
    if (error != nullptr) {
      *error = message;
    }
    return false;
  }
  for (Buffer* b : {&surface_, &axes_, &markerLines_, &markerTriangles_}) {
    gl_.GenBuffers(1, &b->id);
  }
  initialized_ = true;
  return true;
}

bool LandscapeRenderer::setGrid(const LandscapeGrid& grid, std::string* error) {
  try {
    return setMesh(buildSurfaceMesh(grid), error);
  } catch (const std::exception& e) {
    mesh_.reset();
    if (error != nullptr) {
      *error = e.what();
    }
    return false;
  }
}

bool LandscapeRenderer::setMesh(SurfaceMesh mesh, std::string* error) {
  if (!initialized_) {
    if (error != nullptr) {
      *error = "landscape renderer is not initialised";
    }
    return false;
  }
  upload(surface_, mesh.litTriangles, kLitStride);
  upload(axes_, mesh.axisLines, kUnlitStride);
  upload(markerLines_, mesh.markerLines, kUnlitStride);
  upload(markerTriangles_, mesh.markerTriangles, kUnlitStride);
  gl_.BindBuffer(gl::kArrayBuffer, 0);
  mesh_ = std::move(mesh);
  return true;
}

void LandscapeRenderer::upload(Buffer& buffer, const std::vector<float>& data,
                               std::size_t stride) {
  gl_.BindBuffer(gl::kArrayBuffer, buffer.id);
  gl_.BufferData(gl::kArrayBuffer, static_cast<gl::Sizeiptr>(data.size() * sizeof(float)),
                 data.empty() ? nullptr : data.data(), gl::kStaticDraw);
  buffer.vertexCount = static_cast<gl::Sizei>(data.size() / stride);
}

void LandscapeRenderer::drawUnlit(const Buffer& buffer, gl::Enum mode) {
  if (buffer.vertexCount == 0) {
    return;
  }
  const auto stride = static_cast<gl::Sizei>(kUnlitStride * sizeof(float));
  gl_.BindBuffer(gl::kArrayBuffer, buffer.id);
  gl_.VertexAttribPointer(kPosition, 3, gl::kFloat, gl::kFalse, stride, byteOffset(0));
  gl_.VertexAttribPointer(kSecond, 3, gl::kFloat, gl::kFalse, stride, byteOffset(3));
  gl_.DrawArrays(mode, 0, buffer.vertexCount);
}

bool LandscapeRenderer::render(const Camera& camera, int width, int height, double pixelScale,
                               std::string* error) {
  if (!initialized_) {
    if (error != nullptr) {
      *error = "landscape renderer is not initialised";
    }
    return false;
  }
  width = std::max(width, 1);
  height = std::max(height, 1);
  const auto scale = static_cast<float>(std::isfinite(pixelScale) && pixelScale > 0 ? pixelScale
                                                                                      : 1.0);
  gl_.GetError();  // start from a clean error state
  gl_.Viewport(0, 0, width, height);
  gl_.Disable(gl::kScissorTest);
  gl_.Disable(gl::kStencilTest);
  gl_.Disable(gl::kBlend);
  gl_.Disable(gl::kCullFace);
  gl_.ClearColor(static_cast<float>(kLandscapeBackground[0]) / 255.0F,
                 static_cast<float>(kLandscapeBackground[1]) / 255.0F,
                 static_cast<float>(kLandscapeBackground[2]) / 255.0F, 1.0F);
  gl_.DepthMask(1);
  gl_.Clear(gl::kColorBufferBit | gl::kDepthBufferBit);

  if (mesh_) {
    const LandscapeMatrices m = landscapeMatrices(camera, width, height);
    const std::array<float, 16> mvp = toFloat(m.modelViewProjection);
    const std::array<float, 16> modelView = toFloat(m.modelView);
    gl_.Enable(gl::kDepthTest);
    gl_.DepthFunc(gl::kLequal);
    gl_.EnableVertexAttribArray(kPosition);
    gl_.EnableVertexAttribArray(kSecond);

    // Lit surface and floor patches.
    if (surface_.vertexCount > 0) {
      gl_.UseProgram(litProgram_);
      gl_.UniformMatrix4fv(gl_.GetUniformLocation(litProgram_, "u_mvp"), 1, gl::kFalse,
                           mvp.data());
      gl_.UniformMatrix4fv(gl_.GetUniformLocation(litProgram_, "u_modelView"), 1, gl::kFalse,
                           modelView.data());
      const float n = std::sqrt(kLightX * kLightX + kLightY * kLightY + kLightZ * kLightZ);
      gl_.Uniform3f(gl_.GetUniformLocation(litProgram_, "u_lightDirection"), kLightX / n,
                    kLightY / n, kLightZ / n);
      gl_.Uniform1f(gl_.GetUniformLocation(litProgram_, "u_ambient"), kAmbient);
      const auto stride = static_cast<gl::Sizei>(kLitStride * sizeof(float));
      gl_.BindBuffer(gl::kArrayBuffer, surface_.id);
      gl_.EnableVertexAttribArray(kThird);
      gl_.VertexAttribPointer(kPosition, 3, gl::kFloat, gl::kFalse, stride, byteOffset(0));
      gl_.VertexAttribPointer(kSecond, 3, gl::kFloat, gl::kFalse, stride, byteOffset(3));
      gl_.VertexAttribPointer(kThird, 3, gl::kFloat, gl::kFalse, stride, byteOffset(6));
      gl_.DrawArrays(gl::kTriangles, 0, surface_.vertexCount);
      gl_.DisableVertexAttribArray(kThird);
    }

    // Unlit axes, marker stem, then the marker itself on top of everything.
    gl_.UseProgram(unlitProgram_);
    gl_.UniformMatrix4fv(gl_.GetUniformLocation(unlitProgram_, "u_mvp"), 1, gl::kFalse,
                         mvp.data());
    gl_.LineWidth(scale);
    drawUnlit(axes_, gl::kLines);
    gl_.LineWidth(2.0F * scale);
    drawUnlit(markerLines_, gl::kLines);
    gl_.LineWidth(1.0F);
    gl_.Disable(gl::kDepthTest);
    drawUnlit(markerTriangles_, gl::kTriangles);

    gl_.DisableVertexAttribArray(kPosition);
    gl_.DisableVertexAttribArray(kSecond);
    gl_.BindBuffer(gl::kArrayBuffer, 0);
    gl_.UseProgram(0);
  }
  gl_.Disable(gl::kDepthTest);
  const gl::Enum status = gl_.GetError();
  if (status != gl::kNoError) {
    if (error != nullptr) {
      std::ostringstream message;
      message << "OpenGL error 0x" << std::hex << status << " while drawing the landscape";
      *error = message.str();
    }
    return false;
  }
  return true;
}

void LandscapeRenderer::release() {
  if (gl_.DeleteBuffers != nullptr) {
    for (Buffer* b : {&surface_, &axes_, &markerLines_, &markerTriangles_}) {
      if (b->id != 0) {
        gl_.DeleteBuffers(1, &b->id);
      }
      *b = Buffer{};
    }
  }
  if (gl_.DeleteProgram != nullptr) {
    for (gl::Uint* p : {&litProgram_, &unlitProgram_}) {
      if (*p != 0) {
        gl_.DeleteProgram(*p);
      }
      *p = 0;
    }
  }
  initialized_ = false;
}

ScreenPoint projectDataPoint(const SurfaceMesh& mesh, const Camera& camera, int width, int height,
                             double x, double y, double z) {
  return projectPoint(camera, width, height, mesh.frame.toModel(x, y, z));
}

}  // namespace resetlab::ui
