// Tests for gpu/program: includes, defines, and compile errors that name file and line.
#include "gpu/program.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "platform/context.h"

namespace penumbra::gpu {

namespace {

std::filesystem::path shaderTempDir() {
  auto d = std::filesystem::temp_directory_path() / ("penumbra_gpu_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  ::setenv("PENUMBRA_SHADER_DIR", d.c_str(), 1);
  return d;
}

platform::Context& context() {
  static std::unique_ptr<platform::Context> c = platform::createHeadlessContext();
  c->makeCurrent();
  return *c;
}

}  // namespace

TEST(Program, CompileErrorNamesTheIncludedFileAndLine) {
  context();
  auto dir = shaderTempDir();
  std::ofstream(dir / "ok.vert") << "#version 450\nvoid main() { gl_Position = vec4(0.0); }\n";
  std::ofstream(dir / "inc.glsl") << "// helper\nfloat f() {\n  return undefined_name;\n}\n";
  std::ofstream(dir / "bad.frag") << "#version 450\n#include \"inc.glsl\"\nout vec4 c;\nvoid main() { c = vec4(f()); }\n";
  try {
    Program::graphics("ok.vert", "bad.frag");
    FAIL() << "compiled a broken shader";
  } catch (const InternalError& e) {
    std::string msg = e.what();
    EXPECT_NE(msg.find("bad.frag"), std::string::npos) << msg;
    EXPECT_NE(msg.find("inc.glsl:3"), std::string::npos) << msg;
  }
}

TEST(Program, DefinesAndIncludesReachTheCompiler) {
  context();
  auto dir = shaderTempDir();
  std::ofstream(dir / "ok.vert") << "#version 450\nvoid main() { gl_Position = vec4(0.0); }\n";
  std::ofstream(dir / "value.glsl") << "const float kValue = 2.0;\n";
  std::ofstream(dir / "def.frag") << "#version 450\n#include \"value.glsl\"\nout vec4 c;\n"
                                   << "void main() {\n#ifndef NEEDED\n  this does not compile;\n#endif\n  c = vec4(kValue);\n}\n";
  EXPECT_NO_THROW(Program::graphics("ok.vert", "def.frag", {"NEEDED"}));
  EXPECT_THROW(Program::graphics("ok.vert", "def.frag"), InternalError);
  std::string src = loadShaderSource("def.frag", {"NEEDED"});
  EXPECT_EQ(src.rfind("#version 450", 0), 0u);  // #version stays first
  EXPECT_NE(src.find("const float kValue"), std::string::npos);
}

TEST(Program, MissingShaderFileIsAnInternalError) {
  context();
  shaderTempDir();
  EXPECT_THROW(Program::graphics("nope.vert", "nope.frag"), InternalError);
}

}  // namespace penumbra::gpu
