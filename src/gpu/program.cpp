// Program: shader file loading, #include expansion, compilation with file:line errors.
#include "gpu/program.h"

#include <glm/gtc/type_ptr.hpp>

#include <fstream>
#include <regex>
#include <sstream>
#include <utility>

#include "core/error.h"
#include "core/paths.h"
#include "core/text_file.h"

namespace penumbra::gpu {

namespace {

std::string readFile(const std::string& path) {
  std::optional<std::string> text = readTextFile(path);
  if (!text) throw InternalError("cannot read shader " + path);
  return *text;
}

// Expands includes; emits `#line N F` so driver logs point at the right file (F is an index
// into `files`, GLSL's #line takes a number).
std::string expand(const std::string& file, std::vector<std::string>& files, int depth) {
  if (depth > 8) throw InternalError("shader include depth exceeded at " + file);
  int fileIndex = static_cast<int>(files.size());
  files.push_back(file);
  std::istringstream in(readFile(shaderDir() + "/" + file));
  std::ostringstream out;
  if (depth > 0) out << "#line 1 " << fileIndex << "\n";
  static const std::regex includeRe(R"(^\s*#include\s+"([^"]+)\"\s*$)");
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    std::smatch m;
    if (std::regex_match(line, m, includeRe)) {
      out << expand(m[1].str(), files, depth + 1);
      out << "#line " << lineNo + 1 << " " << fileIndex << "\n";
    } else {
      out << line << "\n";
    }
  }
  return out.str();
}

// Turns "0:12(5): error ..." (Mesa) or "0(12) : error ..." (NVIDIA) into "file:12: error ...".
std::string annotateLog(const std::string& log, const std::vector<std::string>& files) {
  std::istringstream in(log);
  std::ostringstream out;
  static const std::regex mesaRe(R"(^(\d+):(\d+)\(\d+\):\s*(.*)$)");
  static const std::regex nvRe(R"(^(\d+)\((\d+)\)\s*:\s*(.*)$)");
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_match(line, m, mesaRe) || std::regex_match(line, m, nvRe)) {
      size_t f = std::stoul(m[1].str());
      out << (f < files.size() ? files[f] : "?") << ":" << m[2].str() << ": " << m[3].str() << "\n";
    } else {
      out << line << "\n";
    }
  }
  return out.str();
}

GLuint compileStage(GLenum stage, const std::string& file, const std::vector<std::string>& defines) {
  std::vector<std::string> files;
  std::string src = expand(file, files, 0);
  // Insert defines after the #version line, then restore line numbering.
  size_t eol = src.find('\n');
  std::string head = src.substr(0, eol + 1);
  std::string tail = src.substr(eol + 1);
  std::string defs;
  for (const std::string& d : defines) defs += "#define " + d + "\n";
  src = head + defs + "#line 2 0\n" + tail;
  GLuint sh = glCreateShader(stage);
  const char* p = src.c_str();
  glShaderSource(sh, 1, &p, nullptr);
  glCompileShader(sh);
  GLint ok = 0;
  glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetShaderiv(sh, GL_INFO_LOG_LENGTH, &len);
    std::string log(static_cast<size_t>(std::max(len, 1)), '\0');
    glGetShaderInfoLog(sh, len, nullptr, log.data());
    glDeleteShader(sh);
    throw InternalError("shader " + file + " failed to compile:\n" + annotateLog(log, files));
  }
  return sh;
}

GLuint link(const std::vector<GLuint>& stages, const std::string& name) {
  GLuint prog = glCreateProgram();
  for (GLuint s : stages) glAttachShader(prog, s);
  glLinkProgram(prog);
  for (GLuint s : stages) glDeleteShader(s);
  GLint ok = 0;
  glGetProgramiv(prog, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetProgramiv(prog, GL_INFO_LOG_LENGTH, &len);
    std::string log(static_cast<size_t>(std::max(len, 1)), '\0');
    glGetProgramInfoLog(prog, len, nullptr, log.data());
    glDeleteProgram(prog);
    throw InternalError("program " + name + " failed to link:\n" + log);
  }
  return prog;
}

}  // namespace

std::string loadShaderSource(const std::string& file, const std::vector<std::string>& defines) {
  std::vector<std::string> files;
  std::string src = expand(file, files, 0);
  size_t eol = src.find('\n');
  std::string defs;
  for (const std::string& d : defines) defs += "#define " + d + "\n";
  return src.substr(0, eol + 1) + defs + src.substr(eol + 1);
}

Program Program::graphics(const std::string& vert, const std::string& frag,
                          const std::vector<std::string>& defines) {
  GLuint v = compileStage(GL_VERTEX_SHADER, vert, defines);
  GLuint f = 0;
  try {
    f = compileStage(GL_FRAGMENT_SHADER, frag, defines);
  } catch (...) {
    glDeleteShader(v);
    throw;
  }
  return Program(link({v, f}, vert + "+" + frag));
}

Program Program::compute(const std::string& comp, const std::vector<std::string>& defines) {
  return Program(link({compileStage(GL_COMPUTE_SHADER, comp, defines)}, comp));
}

Program::Program(Program&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
Program& Program::operator=(Program&& o) noexcept {
  if (this != &o) {
    if (id_) glDeleteProgram(id_);
    id_ = std::exchange(o.id_, 0);
  }
  return *this;
}
Program::~Program() {
  if (id_) glDeleteProgram(id_);
}

void Program::set(const char* n, const glm::vec2& v) const { glProgramUniform2fv(id_, location(n), 1, glm::value_ptr(v)); }
void Program::set(const char* n, const glm::vec3& v) const { glProgramUniform3fv(id_, location(n), 1, glm::value_ptr(v)); }
void Program::set(const char* n, const glm::vec4& v) const { glProgramUniform4fv(id_, location(n), 1, glm::value_ptr(v)); }
void Program::set(const char* n, const glm::mat3& v) const {
  glProgramUniformMatrix3fv(id_, location(n), 1, GL_FALSE, glm::value_ptr(v));
}
void Program::set(const char* n, const glm::mat4& v) const {
  glProgramUniformMatrix4fv(id_, location(n), 1, GL_FALSE, glm::value_ptr(v));
}

}  // namespace penumbra::gpu
