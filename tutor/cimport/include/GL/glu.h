/* GLU for `tutor import-c`: only the types (gluLookAt, gluPerspective and gluOrtho2D need no prototypes here). */
#ifndef TUTOR_GLU_H
#define TUTOR_GLU_H
#include <GL/gl.h>
#endif
