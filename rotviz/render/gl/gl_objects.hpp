// SPDX-License-Identifier: MIT
#pragma once
/// Move-only RAII owners of OpenGL objects. Each wraps one GLuint name created in its
/// constructor and deleted in its destructor; a moved-from owner holds 0 and deletes nothing.
/// They must be destroyed while their context is current (render::gl::Renderer guarantees it by
/// declaring its GL members after the context).
///
/// Failures throw: a shader that does not compile or a program that does not link throws
/// GlError with the driver's info log; an incomplete framebuffer throws with its status.

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "rotviz/render/gl/gl.hpp"

namespace rotviz::render::gl {

struct GlError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Throws GlError("<what>: GL error 0x….") if glGetError() reports an error.
void check(std::string_view what);

template <class Traits>
class Object {
 public:
  Object() : name_(Traits::create()) {
    if (name_ == 0) throw GlError(std::string("could not create GL ") + Traits::kind);
  }
  ~Object() {
    if (name_ != 0) Traits::destroy(name_);
  }
  Object(const Object&) = delete;
  Object& operator=(const Object&) = delete;
  Object(Object&& o) noexcept : name_(std::exchange(o.name_, 0)) {}
  Object& operator=(Object&& o) noexcept {
    if (this != &o) {
      if (name_ != 0) Traits::destroy(name_);
      name_ = std::exchange(o.name_, 0);
    }
    return *this;
  }
  GLuint id() const { return name_; }

 private:
  GLuint name_ = 0;
};

namespace traits {
#define ROTVIZ_GL_GEN_TRAITS(Name, gen, del, kindname) \
  struct Name {                                        \
    static constexpr const char* kind = kindname;      \
    static GLuint create() {                           \
      GLuint n = 0;                                    \
      gen(1, &n);                                      \
      return n;                                        \
    }                                                  \
    static void destroy(GLuint n) { del(1, &n); }      \
  };
ROTVIZ_GL_GEN_TRAITS(Buffer, glGenBuffers, glDeleteBuffers, "buffer")
ROTVIZ_GL_GEN_TRAITS(VertexArray, glGenVertexArrays, glDeleteVertexArrays, "vertex array")
ROTVIZ_GL_GEN_TRAITS(Framebuffer, glGenFramebuffers, glDeleteFramebuffers, "framebuffer")
ROTVIZ_GL_GEN_TRAITS(Renderbuffer, glGenRenderbuffers, glDeleteRenderbuffers, "renderbuffer")
ROTVIZ_GL_GEN_TRAITS(Texture, glGenTextures, glDeleteTextures, "texture")
ROTVIZ_GL_GEN_TRAITS(Query, glGenQueries, glDeleteQueries, "query")
#undef ROTVIZ_GL_GEN_TRAITS
struct Program {
  static constexpr const char* kind = "program";
  static GLuint create() { return glCreateProgram(); }
  static void destroy(GLuint n) { glDeleteProgram(n); }
};
}  // namespace traits

using Buffer = Object<traits::Buffer>;
using VertexArray = Object<traits::VertexArray>;
using Framebuffer = Object<traits::Framebuffer>;
using Renderbuffer = Object<traits::Renderbuffer>;
using Texture = Object<traits::Texture>;
using Query = Object<traits::Query>;

/// A linked program from vertex + fragment source. `name` appears in error messages.
/// Throws GlError with the compile or link info log.
class ShaderProgram {
 public:
  ShaderProgram(std::string_view name, std::string_view vertex_src, std::string_view fragment_src);
  GLuint id() const { return program_.id(); }
  void use() const { glUseProgram(program_.id()); }
  /// Location of a uniform; throws if the program has no active uniform of that name
  /// (a typo must not silently draw with a default value).
  GLint uniform(const char* uniform_name) const;

 private:
  Object<traits::Program> program_;
  std::string name_;
};

/// What depth a RenderTarget has: none; a multisample DEPTH_COMPONENT32F texture (depth
/// peeling's layers, read per sample); DEPTH24_STENCIL8 with a stencil in a renderbuffer (the
/// figure's framebuffer: the stencil marks where a body surface is front-most, for hidden
/// lines); or the same in a multisample texture (the copy of it that depth peeling reads).
enum class Depth { none, float_texture, with_stencil, with_stencil_texture };

/// A framebuffer with an RGBA8 colour attachment (a multisample texture when `samples` > 0, for
/// render/msaa_resolve; a renderbuffer when 0, single-sample) and the depth `depth` says.
/// Throws if incomplete.
class RenderTarget {
 public:
  RenderTarget(int width, int height, int samples, Depth depth);
  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }
  GLuint fbo() const { return fbo_.id(); }
  /// The colour attachment of a multisampled target, a GL_TEXTURE_2D_MULTISAMPLE (so a shader
  /// can resolve it); 0 for a single-sample one (a renderbuffer).
  GLuint color_texture() const { return samples_ > 0 ? color_texture_.id() : 0; }
  /// The depth attachment of a multisampled target with a depth texture, a GL_TEXTURE_2D_MULTISAMPLE; else 0.
  GLuint depth_texture() const {
    return samples_ > 0 && (depth_kind_ == Depth::float_texture || depth_kind_ == Depth::with_stencil_texture)
               ? depth_texture_.id()
               : 0;
  }

 private:
  Framebuffer fbo_;
  Texture color_texture_;
  Texture depth_texture_;
  Renderbuffer color_;
  Renderbuffer depth_;
  int width_, height_, samples_;
  Depth depth_kind_;
};

}  // namespace rotviz::render::gl
