// SPDX-License-Identifier: MIT
#pragma once
/// The one way render/ sees OpenGL: <GL/glcorearb.h>'s core-profile types, and its entry points
/// as pointers that the context fills in when it is made current (OffscreenContext, through
/// eglGetProcAddress or OSMesaGetProcAddress). No GL library is linked: libEGL and libOSMesa are
/// opened only when a context is made, so a process that never draws never loads Mesa (nor the
/// libLLVM under it). Do not include <GL/gl.h> or <GL/osmesa.h> next to this
/// (rotviz/render/gl/context_osmesa.cpp includes them, alone).
///
/// A GL function not in ROTVIZ_GL_FUNCTIONS is not declared: add it there (name, NAME as in
/// glcorearb.h's PFNGL<NAME>PROC).

#include <GL/glcorearb.h>  // without GL_GLEXT_PROTOTYPES: the types and PFNGL…PROC only

#include <string>

#define ROTVIZ_GL_FUNCTIONS(X) \
  X(ActiveTexture, ACTIVETEXTURE) \
  X(AttachShader, ATTACHSHADER) \
  X(BeginQuery, BEGINQUERY) \
  X(BindBuffer, BINDBUFFER) \
  X(BindFramebuffer, BINDFRAMEBUFFER) \
  X(BindRenderbuffer, BINDRENDERBUFFER) \
  X(BindTexture, BINDTEXTURE) \
  X(BindVertexArray, BINDVERTEXARRAY) \
  X(BlendEquation, BLENDEQUATION) \
  X(BlendFunc, BLENDFUNC) \
  X(BlitFramebuffer, BLITFRAMEBUFFER) \
  X(BufferData, BUFFERDATA) \
  X(BufferSubData, BUFFERSUBDATA) \
  X(CheckFramebufferStatus, CHECKFRAMEBUFFERSTATUS) \
  X(Clear, CLEAR) \
  X(ClearColor, CLEARCOLOR) \
  X(ClearDepth, CLEARDEPTH) \
  X(ClearStencil, CLEARSTENCIL) \
  X(ColorMask, COLORMASK) \
  X(CompileShader, COMPILESHADER) \
  X(CreateProgram, CREATEPROGRAM) \
  X(CreateShader, CREATESHADER) \
  X(DeleteBuffers, DELETEBUFFERS) \
  X(DeleteFramebuffers, DELETEFRAMEBUFFERS) \
  X(DeleteProgram, DELETEPROGRAM) \
  X(DeleteQueries, DELETEQUERIES) \
  X(DeleteRenderbuffers, DELETERENDERBUFFERS) \
  X(DeleteShader, DELETESHADER) \
  X(DeleteTextures, DELETETEXTURES) \
  X(DeleteVertexArrays, DELETEVERTEXARRAYS) \
  X(DepthFunc, DEPTHFUNC) \
  X(DepthMask, DEPTHMASK) \
  X(DetachShader, DETACHSHADER) \
  X(Disable, DISABLE) \
  X(DrawArrays, DRAWARRAYS) \
  X(DrawElements, DRAWELEMENTS) \
  X(DrawElementsBaseVertex, DRAWELEMENTSBASEVERTEX) \
  X(Enable, ENABLE) \
  X(EnableVertexAttribArray, ENABLEVERTEXATTRIBARRAY) \
  X(EndQuery, ENDQUERY) \
  X(Finish, FINISH) \
  X(FramebufferRenderbuffer, FRAMEBUFFERRENDERBUFFER) \
  X(FramebufferTexture2D, FRAMEBUFFERTEXTURE2D) \
  X(GenBuffers, GENBUFFERS) \
  X(GenFramebuffers, GENFRAMEBUFFERS) \
  X(GenQueries, GENQUERIES) \
  X(GenRenderbuffers, GENRENDERBUFFERS) \
  X(GenTextures, GENTEXTURES) \
  X(GenVertexArrays, GENVERTEXARRAYS) \
  X(GetError, GETERROR) \
  X(GetIntegerv, GETINTEGERV) \
  X(GetProgramInfoLog, GETPROGRAMINFOLOG) \
  X(GetProgramiv, GETPROGRAMIV) \
  X(GetQueryObjectuiv, GETQUERYOBJECTUIV) \
  X(GetShaderInfoLog, GETSHADERINFOLOG) \
  X(GetShaderiv, GETSHADERIV) \
  X(GetString, GETSTRING) \
  X(GetStringi, GETSTRINGI) \
  X(GetUniformLocation, GETUNIFORMLOCATION) \
  X(LinkProgram, LINKPROGRAM) \
  X(PixelStorei, PIXELSTOREI) \
  X(ReadPixels, READPIXELS) \
  X(RenderbufferStorage, RENDERBUFFERSTORAGE) \
  X(RenderbufferStorageMultisample, RENDERBUFFERSTORAGEMULTISAMPLE) \
  X(Scissor, SCISSOR) \
  X(ShaderSource, SHADERSOURCE) \
  X(StencilFunc, STENCILFUNC) \
  X(StencilOp, STENCILOP) \
  X(TexImage2D, TEXIMAGE2D) \
  X(TexImage2DMultisample, TEXIMAGE2DMULTISAMPLE) \
  X(TexParameteri, TEXPARAMETERI) \
  X(Uniform1f, UNIFORM1F) \
  X(Uniform1i, UNIFORM1I) \
  X(Uniform2f, UNIFORM2F) \
  X(Uniform3f, UNIFORM3F) \
  X(Uniform3fv, UNIFORM3FV) \
  X(UniformMatrix4fv, UNIFORMMATRIX4FV) \
  X(UseProgram, USEPROGRAM) \
  X(VertexAttribPointer, VERTEXATTRIBPOINTER) \
  X(Viewport, VIEWPORT)

namespace rotviz::render::gl {

#define ROTVIZ_GL_DECLARE(name, NAME) extern PFNGL##NAME##PROC gl##name;
ROTVIZ_GL_FUNCTIONS(ROTVIZ_GL_DECLARE)
#undef ROTVIZ_GL_DECLARE

/// Points every function of ROTVIZ_GL_FUNCTIONS at the entry points that `get` (a context API's
/// lookup by name: eglGetProcAddress, OSMesaGetProcAddress) gives, unless they already are.
/// Returns the first name `get` does not know, or "" when all are there. Process-wide: the
/// contexts of one API draw at a time (a process that switches API reloads them).
std::string load_gl_functions(void* (*get)(const char* name));

}  // namespace rotviz::render::gl

// The pointers under GL's own names in every namespace, as the prototypes were.
#define ROTVIZ_GL_USING(name, NAME) using rotviz::render::gl::gl##name;
ROTVIZ_GL_FUNCTIONS(ROTVIZ_GL_USING)
#undef ROTVIZ_GL_USING
