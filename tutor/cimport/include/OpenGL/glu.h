/* macOS spells it <OpenGL/glu.h>. */
#include <GL/glu.h>
