/* <glut.h> (a glut.h copied beside the program on Windows) is GLUT's <GL/glut.h>. */
#include <GL/glut.h>
