// SPDX-License-Identifier: MIT
#include "rotviz/render/gl/gl_objects.hpp"

#include <cstdio>
#include <vector>

namespace rotviz::render::gl {

void check(std::string_view what) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "0x%04X", e);
    throw GlError(std::string(what) + ": GL error " + buf);
  }
}

namespace {

struct Shader {
  GLuint id;
  explicit Shader(GLenum type) : id(glCreateShader(type)) {}
  ~Shader() { glDeleteShader(id); }
  Shader(const Shader&) = delete;
  Shader& operator=(const Shader&) = delete;
};

std::string shader_log(GLuint s) {
  GLint len = 0;
  glGetShaderiv(s, GL_INFO_LOG_LENGTH, &len);
  std::vector<char> log(static_cast<std::size_t>(len > 1 ? len : 1), '\0');
  glGetShaderInfoLog(s, len, nullptr, log.data());
  return log.data();
}

void compile(const Shader& s, std::string_view src, std::string_view program, const char* stage) {
  if (s.id == 0) throw GlError(std::string("could not create ") + stage + " shader");
  const char* p = src.data();
  const GLint n = static_cast<GLint>(src.size());
  glShaderSource(s.id, 1, &p, &n);
  glCompileShader(s.id);
  GLint ok = GL_FALSE;
  glGetShaderiv(s.id, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE)
    throw GlError(std::string(program) + ": " + stage + " shader does not compile:\n" +
                  shader_log(s.id));
}

}  // namespace

ShaderProgram::ShaderProgram(std::string_view name, std::string_view vertex_src,
                             std::string_view fragment_src)
    : name_(name) {
  Shader vs(GL_VERTEX_SHADER), fs(GL_FRAGMENT_SHADER);
  compile(vs, vertex_src, name, "vertex");
  compile(fs, fragment_src, name, "fragment");
  const GLuint p = program_.id();
  glAttachShader(p, vs.id);
  glAttachShader(p, fs.id);
  glLinkProgram(p);
  GLint ok = GL_FALSE;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  glDetachShader(p, vs.id);
  glDetachShader(p, fs.id);
  if (ok != GL_TRUE) {
    GLint len = 0;
    glGetProgramiv(p, GL_INFO_LOG_LENGTH, &len);
    std::vector<char> log(static_cast<std::size_t>(len > 1 ? len : 1), '\0');
    glGetProgramInfoLog(p, len, nullptr, log.data());
    throw GlError(std::string(name) + ": program does not link:\n" + log.data());
  }
}

GLint ShaderProgram::uniform(const char* uniform_name) const {
  const GLint loc = glGetUniformLocation(program_.id(), uniform_name);
  if (loc < 0) throw GlError(name_ + ": no active uniform \"" + uniform_name + "\"");
  return loc;
}

RenderTarget::RenderTarget(int width, int height, int samples, Depth depth)
    : width_(width), height_(height), samples_(samples), depth_kind_(depth) {
  const bool with_depth = depth != Depth::none;
  const bool stencil = depth == Depth::with_stencil || depth == Depth::with_stencil_texture;
  const GLenum depth_format = stencil ? GL_DEPTH24_STENCIL8 : GL_DEPTH_COMPONENT32F;
  const GLenum attachment = stencil ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT;
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  if (samples > 0) {
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, color_texture_.id());
    glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, GL_RGBA8, width, height, GL_TRUE);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE, color_texture_.id(), 0);
  } else {
    glBindRenderbuffer(GL_RENDERBUFFER, color_.id());
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_.id());
  }
  if (with_depth) {
    glBindRenderbuffer(GL_RENDERBUFFER, depth_.id());
    // The figure's framebuffer: 24-bit depth and the stencil of the hidden-line pass in 32
    // bits (32-bit float depth with a stencil is 64 bits a sample in llvmpipe). Depth peeling's
    // layers: 32-bit float, so that a layer's depth compares exactly with gl_FragCoord.z.
    // (Before the stencil, 32-bit float depth was ~1 % cheaper than 24-bit; 16-bit was slower
    // still and moved pixels of lines lying on faces.)
    if (samples > 0 && depth != Depth::with_stencil) {
      glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, depth_texture_.id());
      glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, depth_format, width, height, GL_TRUE);
      glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
      glFramebufferTexture2D(GL_FRAMEBUFFER, attachment, GL_TEXTURE_2D_MULTISAMPLE, depth_texture_.id(), 0);
    } else {
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, depth_format, width, height);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, depth_.id());
    }
  }
  check("allocating a " + std::to_string(width) + "x" + std::to_string(height) + " render target");
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "0x%04X", status);
    throw GlError(std::string("framebuffer incomplete (status ") + buf + ") for " +
                  std::to_string(width) + "x" + std::to_string(height) + ", " +
                  std::to_string(samples) + " samples");
  }
  if (samples > 0) {
    GLint got = 0;
    glGetIntegerv(GL_SAMPLES, &got);
    samples_ = got;
  }
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
}

}  // namespace rotviz::render::gl
