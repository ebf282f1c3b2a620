#pragma once
// OpenGL 3.3 core entry points. No loader is packaged on Debian: Mesa exports the core functions,
// so prototypes from glcorearb.h link directly against libGL (OpenGL::GL).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>
