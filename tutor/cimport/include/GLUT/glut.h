/* macOS spells it <GLUT/glut.h>. */
#include <GL/glut.h>
