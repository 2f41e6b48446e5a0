#include "render/shader.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "render/embedded.hpp"

namespace render {
namespace {

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

std::string shader_log(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<size_t>(length > 0 ? length : 0), '\0');
  if (length > 0) glGetShaderInfoLog(shader, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

std::string program_log(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<size_t>(length > 0 ? length : 0), '\0');
  if (length > 0) glGetProgramInfoLog(program, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

}  // namespace

ShaderSource embedded_shader(std::string_view name) {
  GLenum stage = GL_FRAGMENT_SHADER;
  if (ends_with(name, ".vert.glsl")) stage = GL_VERTEX_SHADER;
  else if (!ends_with(name, ".frag.glsl"))
    throw ShaderError(std::string(name) + ": shader file names end in .vert.glsl or .frag.glsl");
  // Report it as the source file it was embedded from: "shaders/mesh.frag.glsl: compile error: ...".
  static std::unordered_map<std::string, std::string> display_names;
  const std::string& shown = display_names.try_emplace(std::string(name), "shaders/" + std::string(name)).first->second;
  return {stage, shown, find_embedded(embedded::shader_files(), name)};
}

Shader::Shader(const ShaderSource& source) : id_(glCreateShader(source.stage)) {
  if (id_ == 0) throw ShaderError(std::string(source.name) + ": glCreateShader failed");
  // The version line comes first (gl::kShaderHeader: GLSL 330 core or ES 3.00, chosen at build
  // time), then "#line 1" so the driver's line numbers are the file's.
  const std::string header = std::string(gl::kShaderHeader) + "#line 1\n";
  const char* texts[2] = {header.data(), source.text.data()};
  const GLint lengths[2] = {static_cast<GLint>(header.size()), static_cast<GLint>(source.text.size())};
  glShaderSource(id_, 2, texts, lengths);
  glCompileShader(id_);
  GLint ok = GL_FALSE;
  glGetShaderiv(id_, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::string message = std::string(source.name) + ": compile error:\n" + shader_log(id_);
    glDeleteShader(id_);
    id_ = 0;
    throw ShaderError(message);
  }
}

Shader::~Shader() {
  if (id_ != 0) glDeleteShader(id_);
}
Shader::Shader(Shader&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
Shader& Shader::operator=(Shader&& other) noexcept {
  if (this != &other) {
    if (id_ != 0) glDeleteShader(id_);
    id_ = std::exchange(other.id_, 0);
  }
  return *this;
}

Program::Program(std::initializer_list<ShaderSource> sources) {
  std::vector<Shader> shaders;  // compiled first: a compile error names its own file
  std::string names;
  for (const ShaderSource& s : sources) {
    shaders.emplace_back(s);
    names += (names.empty() ? "" : " + ") + std::string(s.name);
  }
  id_ = glCreateProgram();
  for (const Shader& s : shaders) glAttachShader(id_, s.id());
  glLinkProgram(id_);
  for (const Shader& s : shaders) glDetachShader(id_, s.id());
  GLint ok = GL_FALSE;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::string message = names + ": link error:\n" + program_log(id_);
    glDeleteProgram(id_);
    id_ = 0;
    throw ShaderError(message);
  }
}

Program::~Program() {
  if (id_ != 0) glDeleteProgram(id_);
}
Program::Program(Program&& other) noexcept
    : id_(std::exchange(other.id_, 0)), locations_(std::move(other.locations_)) {}
Program& Program::operator=(Program&& other) noexcept {
  if (this != &other) {
    if (id_ != 0) glDeleteProgram(id_);
    id_ = std::exchange(other.id_, 0);
    locations_ = std::move(other.locations_);
  }
  return *this;
}

GLint Program::location(const char* name) {
  auto it = locations_.find(name);
  if (it == locations_.end()) it = locations_.emplace(name, glGetUniformLocation(id_, name)).first;
  return it->second;
}

void Program::set(const char* name, int v) { glUniform1i(location(name), v); }
void Program::set(const char* name, float v) { glUniform1f(location(name), v); }
void Program::set(const char* name, const glm::vec2& v) { glUniform2fv(location(name), 1, glm::value_ptr(v)); }
void Program::set(const char* name, const glm::vec3& v) { glUniform3fv(location(name), 1, glm::value_ptr(v)); }
void Program::set(const char* name, const glm::vec4& v) { glUniform4fv(location(name), 1, glm::value_ptr(v)); }
void Program::set(const char* name, const glm::mat3& m) {
  glUniformMatrix3fv(location(name), 1, GL_FALSE, glm::value_ptr(m));
}
void Program::set(const char* name, const glm::mat4& m) {
  glUniformMatrix4fv(location(name), 1, GL_FALSE, glm::value_ptr(m));
}

}  // namespace render
