// core/shader_math.h against live GLSL on llvmpipe: pow, log2 and exp2 of 65,536 inputs each, for
// several exponents, must equal the C emulation bit for bit. (The dot order and normalize are
// pinned end to end: the plane model equals Mesa smooth on every pixel, test_conformance in CTest.)
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "core/renderer.h"
#include "core/shader_math.h"
#include "reference/gl_context.h"
#include "reference/gl_functions.h"

namespace pcphong {
namespace {

constexpr int kSide = 256;
constexpr std::uint32_t kBase = 0x358637bdu;  // 1e-6f; 65,536 steps of 2553 ulps reach 1.0f
constexpr std::uint32_t kStep = 2553u;

const char* kVertex = R"(#version 330 core
void main() {  // one triangle that covers the viewport
  vec2 p = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID & 2) * 2 - 1));
  gl_Position = vec4(p, 0.0, 1.0);
})";

const char* kFragment = R"(#version 330 core
uniform uint u_base;
uniform uint u_step;
uniform float u_y;
layout(location = 0) out vec4 o;
void main() {
  uint i = uint(gl_FragCoord.y) * 256u + uint(gl_FragCoord.x);
  float x = uintBitsToFloat(u_base + i * u_step);
  float e = (x * 2.0 - 1.0) * 130.0;  // exp2 over [-130, 130]: both clamps
  o = vec4(pow(x, u_y), log2(x), exp2(e), e);
})";

float input(int i) { return std::bit_cast<float>(kBase + std::uint32_t(i) * kStep); }

class MesaShaderMath : public ::testing::Test {
 protected:
  void SetUp() override {
    setenv("GALLIUM_DRIVER", "llvmpipe", 1);
    setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
    context_ = make_egl_context();
    gl_ = load_gl_functions(*context_);
  }
  GLuint shader(GLenum type, const char* text) {
    const GLuint s = gl_.CreateShader(type);
    gl_.ShaderSource(s, 1, &text, nullptr);
    gl_.CompileShader(s);
    GLint ok = 0;
    gl_.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
    EXPECT_TRUE(ok);
    return s;
  }
  // The shader's four outputs for every pixel, with exponent y.
  std::vector<float> run(float y) {
    const GLuint p = gl_.CreateProgram();
    gl_.AttachShader(p, shader(GL_VERTEX_SHADER, kVertex));
    gl_.AttachShader(p, shader(GL_FRAGMENT_SHADER, kFragment));
    gl_.LinkProgram(p);
    gl_.UseProgram(p);
    gl_.Uniform1ui(gl_.GetUniformLocation(p, "u_base"), kBase);
    gl_.Uniform1ui(gl_.GetUniformLocation(p, "u_step"), kStep);
    gl_.Uniform1f(gl_.GetUniformLocation(p, "u_y"), y);
    GLuint tex = 0, fbo = 0, vao = 0;
    gl_.GenTextures(1, &tex);
    gl_.BindTexture(GL_TEXTURE_2D, tex);
    gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, kSide, kSide, 0, GL_RGBA, GL_FLOAT, nullptr);
    gl_.GenFramebuffers(1, &fbo);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
    gl_.GenVertexArrays(1, &vao);
    gl_.BindVertexArray(vao);
    gl_.Viewport(0, 0, kSide, kSide);
    gl_.DrawArrays(GL_TRIANGLES, 0, 3);
    std::vector<float> out(std::size_t(kSide) * kSide * 4);
    gl_.ReadPixels(0, 0, kSide, kSide, GL_RGBA, GL_FLOAT, out.data());
    EXPECT_EQ(gl_.GetError(), GLenum(GL_NO_ERROR));
    return out;
  }
  std::unique_ptr<GlContext> context_;
  GlFunctions gl_;
};

std::uint32_t bits(float v) { return std::bit_cast<std::uint32_t>(v); }

TEST_F(MesaShaderMath, PowLog2AndExp2EqualLlvmpipeBitForBit) {
  for (float y : {1.0f, 2.5f, 5.0f, 30.0f, 128.0f}) {
    const std::vector<float> glsl = run(y);
    int pow_off = 0, log2_off = 0, exp2_off = 0;
    for (int i = 0; i < kSide * kSide; ++i) {
      const float x = input(i), e = glsl[std::size_t(i) * 4 + 3];
      pow_off += bits(glsl[std::size_t(i) * 4 + 0]) != bits(llvmpipe_pow(x, y));
      log2_off += bits(glsl[std::size_t(i) * 4 + 1]) != bits(llvmpipe_log2(x));
      exp2_off += bits(glsl[std::size_t(i) * 4 + 2]) != bits(llvmpipe_exp2(e));
    }
    EXPECT_EQ(pow_off, 0) << "pow(x, " << y << ")";
    EXPECT_EQ(log2_off, 0) << "log2";
    EXPECT_EQ(exp2_off, 0) << "exp2";
  }
}

}  // namespace
}  // namespace pcphong
