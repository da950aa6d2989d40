/* macOS spells it <OpenGL/gl.h>. */
#include <GL/gl.h>
