// GLSL shader programs. Compile and link errors throw ShaderError whose message names the shader
// file(s) and carries the driver's log, e.g. "mesh.frag.glsl: compile error:\n0:12(3): error: ...".
#pragma once

#include "render/gl.hpp"
#include <glm/glm.hpp>

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>

namespace render {

struct ShaderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ShaderSource {
  GLenum stage;            // GL_VERTEX_SHADER or GL_FRAGMENT_SHADER
  std::string_view name;   // file name, for error messages
  std::string_view text;   // GLSL without its #version line: valid as 330 core and as ES 3.00
};

// The embedded shader file shaders/NAME as a ShaderSource (stage from the name: *.vert.glsl,
// *.frag.glsl). Throws if there is no such embedded file.
ShaderSource embedded_shader(std::string_view name);

class Shader {
 public:
  explicit Shader(const ShaderSource& source);  // throws ShaderError
  ~Shader();
  Shader(Shader&& other) noexcept;
  Shader& operator=(Shader&& other) noexcept;
  Shader(const Shader&) = delete;
  Shader& operator=(const Shader&) = delete;
  GLuint id() const { return id_; }

 private:
  GLuint id_ = 0;
};

class Program {
 public:
  explicit Program(std::initializer_list<ShaderSource> sources);  // throws ShaderError
  ~Program();
  Program(Program&& other) noexcept;
  Program& operator=(Program&& other) noexcept;
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  GLuint id() const { return id_; }
  void use() const { glUseProgram(id_); }
  // Uniform setters by name (the program must be in use). A name the linker optimized away is ignored.
  // Not const: a uniform is the program's state, and the first use of a name caches its location.
  void set(const char* name, int v);
  void set(const char* name, float v);
  void set(const char* name, const glm::vec2& v);
  void set(const char* name, const glm::vec3& v);
  void set(const char* name, const glm::vec4& v);
  void set(const char* name, const glm::mat3& m);
  void set(const char* name, const glm::mat4& m);

 private:
  GLint location(const char* name);  // cached: looked up once per name
  GLuint id_ = 0;
  std::unordered_map<std::string, GLint> locations_;
};

}  // namespace render
