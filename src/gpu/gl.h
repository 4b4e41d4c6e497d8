// The one place OpenGL 4.5 core is included from (prototypes via GL_GLEXT_PROTOTYPES).
#pragma once
#include <GL/glcorearb.h>
