/* GLEW for `tutor import-c`: GL's declarations (<GL/gl.h>); there are no extensions to load, and
 * glewInit() succeeds.  The values are GLEW's (glew.h 2.x: GLEW_OK 0). */
#ifndef TUTOR_GLEW_H
#define TUTOR_GLEW_H
#include <GL/gl.h>
#define GLEW_OK 0
extern GLboolean glewExperimental;
GLenum glewInit(void);
#endif
