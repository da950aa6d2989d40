// NULL where a number goes (C++'s NULL is 0), as homework writes it; written for the project's tests,
// compiled with g++ and freeglut and grabbed against `tutor render`.
#include <GL/glut.h>
#include <cstdlib>

int shade = NULL;
float light_ambient[4] = {NULL, NULL, NULL, 1.0f};

void display()
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLightfv(GL_LIGHT0, GL_AMBIENT, light_ambient);
    if (shade == NULL)
        glShadeModel(GL_SMOOTH);
    glutSolidTorus(0.2, 0.5, 24, 32);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("NULL as a number");
    glMatrixMode(GL_PROJECTION);
    glOrtho(-1.0, 1.0, -0.75, 0.75, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
