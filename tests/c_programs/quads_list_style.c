/* GL_QUADS and GL_QUAD_STRIP compiled into a display list, smoothly lit by a point light: Mesa splits
 * a quad of a list on the other diagonal than glBegin drawn at once (tests/test_cimport.py).
 * Written for the tutor's tests. */
/* GL_QUADS and GL_QUAD_STRIP, smoothly lit by a point light: the diagonal Mesa splits each quad on
 * shows (tests/test_cimport.py). Written for the tutor's tests. */
#include <GL/glut.h>
static GLuint list;
static void shapes(void);
static void display(void)
{
    GLfloat pos[] = { 0.3f, 0.8f, 1.2f, 1.0f };
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glCallList(list);
    glFlush();
}
static void shapes(void)
{
    int i;
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 3; i++) {
        float x = -0.9f + 0.6f * i;
        glNormal3f(0.3f * i - 0.4f, 0.2f, 1.0f); glVertex3f(x, -0.8f, 0.0f);
        glNormal3f(-0.3f * i + 0.5f, -0.3f, 1.0f); glVertex3f(x + 0.1f * i, 0.8f, -0.2f * i);
    }
    glEnd();
    glBegin(GL_QUADS);
    glNormal3f(0.5f, 0.0f, 1.0f); glVertex3f(-0.9f, -0.95f, 0.1f);
    glNormal3f(-0.5f, 0.0f, 1.0f); glVertex3f(0.9f, -0.95f, 0.1f);
    glNormal3f(0.0f, 0.5f, 1.0f); glVertex3f(0.9f, -0.85f, 0.1f);
    glNormal3f(0.0f, -0.5f, 1.0f); glVertex3f(-0.9f, -0.85f, 0.1f);
    glEnd();
}
int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(300, 300);
    glutCreateWindow("strip");
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glEnable(GL_DEPTH_TEST);
    list = glGenLists(1); glNewList(list, GL_COMPILE); shapes(); glEndList();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
