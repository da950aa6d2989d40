/* GLU for `tutor import-c`: the types and the quadric enums. */
#ifndef TUTOR_GLU_H
#define TUTOR_GLU_H
#include <GL/gl.h>
typedef struct GLUquadric GLUquadric;
typedef GLUquadric GLUquadricObj;
#define GLU_SMOOTH 100000
#define GLU_FLAT 100001
#define GLU_NONE 100002
#define GLU_POINT 100010
#define GLU_LINE 100011
#define GLU_FILL 100012
#define GLU_SILHOUETTE 100013
#define GLU_OUTSIDE 100020
#define GLU_INSIDE 100021
#endif
