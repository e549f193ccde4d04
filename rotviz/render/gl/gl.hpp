// SPDX-License-Identifier: MIT
#pragma once
/// The one way render/ sees OpenGL: core-profile prototypes from <GL/glcorearb.h>, resolved at
/// link time against libOSMesa (which exports every GL entry point). Do not include <GL/gl.h>
/// or <GL/osmesa.h> next to this (rotviz/render/gl/context.cpp is the one file that does, alone).

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
