/* A lit teapot drawn with calls the tutor does not model, none of which changes the first frame's pixels
 * (tests/test_cimport_decl.py: the import warns of each and still matches the window):
 * blending on with opaque colors, a stencil function with the stencil test off, texture parameters
 * with texturing off, bitmap text at a raster position outside the window, GL_ACCUM cleared, the
 * modelview matrix read back and loaded again, an idle callback (the first frame is t = 0), a
 * typedef'd color array set with nested braces, a 3-number ambient array and display passed by address.
 * Written for this project (issue 22). */
#include <GL/glut.h>

typedef GLfloat color[4];
static color colors[] = {{0.1f, 0.5f, 0.8f, 1.0f}, {1.0f, 1.0f, 1.0f, 1.0f}};
static GLfloat ambient3[] = {0.3f, 0.2f, 0.1f};
static float angle = 0.0f;

static void display(void)
{
    GLfloat m[16];
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(angle, 0.0f, 1.0f, 0.0f);
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    glLoadMatrixf(m);
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient3);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, colors[0]);
    glMaterialfv(GL_FRONT, GL_SPECULAR, colors[1]);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    if (glIsEnabled(GL_LIGHTING))
        glutSolidTeapot(1.0);
    glPopMatrix();
    glRasterPos3f(100.0f, 100.0f, 0.0f);
    glutBitmapCharacter(GLUT_BITMAP_HELVETICA_18, 'A');
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double) w / (double) h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.5, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

static void idle(void)
{
    angle += 1.0f;
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_ACCUM | GLUT_STENCIL);
    glutInitWindowSize(320, 240);
    glutCreateWindow("unmodelled calls");
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glutDisplayFunc(&display);
    glutReshapeFunc(reshape);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
