/* glDepthFunc(GL_LEQUAL): a second pass over the same quads wins, as multi-pass programs draw
 * (written for the tutor's tests). */
#include <GL/glut.h>

static void quads(void)
{
    glBegin(GL_QUADS);
    glVertex3f(-0.9, -0.9, 0.2); glVertex3f(0.1, -0.9, 0.2); glVertex3f(0.1, 0.6, 0.2); glVertex3f(-0.9, 0.6, 0.2);
    glVertex3f(-0.3, -0.4, -0.3); glVertex3f(0.8, -0.4, 0.5); glVertex3f(0.8, 0.9, 0.5); glVertex3f(-0.3, 0.9, -0.3);
    glEnd();
}

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(0.9, 0.2, 0.1);
    quads();
    glColor3f(0.1, 0.6, 0.9);
    quads();
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(300, 300);
    glutCreateWindow("GL_LEQUAL");
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
