/* Two homework slips (issue 22's follow-up held-out set): glOrtho with left = right (a copy-paste of
 * the w > h branch), which GL refuses with GL_INVALID_VALUE and ignores, so the projection stays the
 * identity; and strlen() of a char array.  Written for the project's tests; compiled with gcc and
 * freeglut and grabbed against `tutor render`. */
#include <GL/glut.h>
#include <string.h>

char title[] = "ab";
GLfloat behind[4] = {0.0f, 0.0f, -1.0f, 0.0f};

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(1.5 * (GLfloat) w / (GLfloat) h, 1.5 * (GLfloat) w / (GLfloat) h, -1.5, 1.5, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLightfv(GL_LIGHT0, GL_POSITION, behind);
    glutSolidSphere(0.7, 32, 16);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(200 + 100 * (int) strlen(title), 300);
    glutCreateWindow(title);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
