// SPDX-License-Identifier: GPL-3.0-or-later
#include "gl_functions.hpp"

namespace resetlab::ui::gl {

namespace {

class TableLoader {
public:
  explicit TableLoader(Loader loader) : loader_(loader) {}

  // Casting between function-pointer types is well defined; the pointer is only called through
  // its real type.
  template <class F>
  void operator()(F& slot, const char* name) {
    const Proc proc = loader_(name);
    slot = reinterpret_cast<F>(proc);
    if (proc == nullptr) {
      missing_ += missing_.empty() ? "" : ", ";
      missing_ += name;
    }
  }

  const std::string& missing() const { return missing_; }

private:
  Loader loader_;
  std::string missing_;
};

}  // namespace

bool loadFunctions(Functions& table, Loader loader, std::string* error) {
  table = Functions{};
  if (loader == nullptr) {
    if (error != nullptr) {
      *error = "no OpenGL function loader";
    }
    return false;
  }
  TableLoader load(loader);
  load(table.Viewport, "glViewport");
  load(table.ClearColor, "glClearColor");
  load(table.Clear, "glClear");
  load(table.Enable, "glEnable");
  load(table.Disable, "glDisable");
  load(table.DepthFunc, "glDepthFunc");
  load(table.DepthMask, "glDepthMask");
  load(table.LineWidth, "glLineWidth");
  load(table.Finish, "glFinish");
  load(table.PixelStorei, "glPixelStorei");
  load(table.ReadPixels, "glReadPixels");
  load(table.GetError, "glGetError");
  load(table.GetString, "glGetString");
  load(table.CreateShader, "glCreateShader");
  load(table.ShaderSource, "glShaderSource");
  load(table.CompileShader, "glCompileShader");
  load(table.GetShaderiv, "glGetShaderiv");
  load(table.GetShaderInfoLog, "glGetShaderInfoLog");
  load(table.DeleteShader, "glDeleteShader");
  load(table.CreateProgram, "glCreateProgram");
  load(table.AttachShader, "glAttachShader");
  load(table.BindAttribLocation, "glBindAttribLocation");
  load(table.LinkProgram, "glLinkProgram");
  load(table.GetProgramiv, "glGetProgramiv");
  load(table.GetProgramInfoLog, "glGetProgramInfoLog");
  load(table.UseProgram, "glUseProgram");
  load(table.DeleteProgram, "glDeleteProgram");
  load(table.GetUniformLocation, "glGetUniformLocation");
  load(table.UniformMatrix4fv, "glUniformMatrix4fv");
  load(table.Uniform3f, "glUniform3f");
  load(table.Uniform1f, "glUniform1f");
  load(table.GenBuffers, "glGenBuffers");
  load(table.BindBuffer, "glBindBuffer");
  load(table.BufferData, "glBufferData");
  load(table.DeleteBuffers, "glDeleteBuffers");
  load(table.VertexAttribPointer, "glVertexAttribPointer");
  load(table.EnableVertexAttribArray, "glEnableVertexAttribArray");
  load(table.DisableVertexAttribArray, "glDisableVertexAttribArray");
  load(table.DrawArrays, "glDrawArrays");
  if (!load.missing().empty()) {
    if (error != nullptr) {
      *error = "OpenGL entry points not available: " + load.missing();
    }
    table = Functions{};
    return false;
  }
  return true;
}

}  // namespace resetlab::ui::gl
