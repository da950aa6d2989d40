/* freeglut for `tutor import-c`: the same as <GL/glut.h>. */
#include <GL/glut.h>
