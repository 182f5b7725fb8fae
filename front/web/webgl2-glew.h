// Force-included (-include) ahead of every source file of the browser build (front/web/web.cmake): the
// app's code includes <GL/glew.h> and asks GLEW what the context offers, as on the desktop. In a
// browser that header is emscripten's GLEW stand-in, which declares the GL entry points (WebGL2's
// are all there) but reports OpenGL 2.1. The context is WebGL2 (OpenGL ES 3.0), which has what the
// app uses of OpenGL 3.0-3.2: vertex array objects, framebuffer attachment queries, blits. What
// WebGL2 names differently or lacks is mapped here, so that the app's code runs unchanged:
//  - its default framebuffer has one colour buffer, GL_BACK (no GL_BACK_LEFT or GL_FRONT_LEFT),
//    and no GL_DOUBLEBUFFER query: that query asks a harmless boolean instead, whatever it answers
//    names GL_BACK;
//  - it has no GL_MULTISAMPLE and no GL_FRAMEBUFFER_SRGB switch (its canvas is never sRGB-encoded
//    and, made without antialias, never multisampled): the ID pass, which turns these off,
//    turns off GL_SAMPLE_ALPHA_TO_COVERAGE and GL_DITHER instead, which WebGL2 has.
// glPolygonMode, which WebGL2 lacks too, has its own code in geometry.cpp (the arcball).
#pragma once

#include <GL/glew.h>

#undef GLEW_VERSION_3_0
#undef GLEW_VERSION_3_1
#undef GLEW_VERSION_3_2
#define GLEW_VERSION_3_0 1
#define GLEW_VERSION_3_1 1
#define GLEW_VERSION_3_2 1
#ifndef GLEW_ERROR_NO_GLX_DISPLAY
#define GLEW_ERROR_NO_GLX_DISPLAY 4  // GLEW's value; never returned in a browser
#endif

#undef GL_BACK_LEFT
#undef GL_FRONT_LEFT
#undef GL_DOUBLEBUFFER
#undef GL_MULTISAMPLE
#undef GL_FRAMEBUFFER_SRGB
#define GL_BACK_LEFT GL_BACK
#define GL_FRONT_LEFT GL_BACK
#define GL_DOUBLEBUFFER GL_DEPTH_WRITEMASK
#define GL_MULTISAMPLE GL_SAMPLE_ALPHA_TO_COVERAGE
#define GL_FRAMEBUFFER_SRGB GL_DITHER
