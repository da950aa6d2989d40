/* Gouraud shading of colors, lighting off: a triangle and a fan, in the style of
 * the red book's smooth.c (written for the tutor's tests). */
#include <GL/glut.h>
#include <math.h>

#define FAN_SIDES 6

void init(void)
{
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glShadeModel(GL_SMOOTH);
}

void triangle(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1.0, 0.0, 0.0);
    glVertex2f(3.0, 3.0);
    glColor3f(0.0, 1.0, 0.0);
    glVertex2f(17.0, 3.0);
    glColor3f(0.0, 0.0, 1.0);
    glVertex2f(3.0, 17.0);
    glEnd();
}

void fan(float cx, float cy, float r)
{
    int k;

    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1.0, 1.0, 1.0);
    glVertex2f(cx, cy);
    for (k = 0; k <= FAN_SIDES; k++) {
        float a = 2.0f * (float) M_PI * k / FAN_SIDES;
        glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), 0.25f);
        glVertex2f(cx + r * cosf(a), cy + r * sinf(a));
    }
    glEnd();
}

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    triangle();
    fan(21.0, 20.0, 6.0);
    glFlush();
}

void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei) w, (GLsizei) h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        gluOrtho2D(0.0, 30.0, 0.0, 30.0 * (GLfloat) h / (GLfloat) w);
    else
        gluOrtho2D(0.0, 30.0 * (GLfloat) w / (GLfloat) h, 0.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(500, 500);
    glutCreateWindow(argv[0]);
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
