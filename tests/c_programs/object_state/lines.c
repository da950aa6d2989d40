/* Axes drawn unlit with GL_LINES in their colors, a lit GL_LINE_STRIP spiral and a GL_LINE_LOOP
 * square in smooth colors beside a solid sphere (written for the tutor's tests). */
#include <GL/glut.h>
#include <math.h>

void init(void)
{
    GLfloat light_position[] = { 1.0, 1.0, 1.0, 0.0 };

    glClearColor(0.0, 0.0, 0.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
}

void display(void)
{
    int k;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_LIGHTING);
    glBegin(GL_LINES);
    glColor3f(1.0, 0.0, 0.0); glVertex3f(-1.8, -1.2, 0.0); glVertex3f(1.8, -1.2, 0.0);
    glColor3f(0.0, 1.0, 0.0); glVertex3f(-1.8, -1.2, 0.0); glVertex3f(-1.8, 1.2, 0.0);
    glEnd();
    glBegin(GL_LINE_LOOP);
    glColor3f(1.0, 1.0, 0.0); glVertex2f(0.6, 0.2);
    glColor3f(0.0, 1.0, 1.0); glVertex2f(1.6, 0.2);
    glColor3f(1.0, 0.0, 1.0); glVertex2f(1.6, 1.1);
    glColor3f(1.0, 1.0, 1.0); glVertex2f(0.6, 1.1);
    glEnd();
    glEnable(GL_LIGHTING);

    glBegin(GL_LINE_STRIP);
    for (k = 0; k <= 40; k++) {
        GLfloat a = k * 0.3f, r = 0.05f + k * 0.02f;
        glNormal3f(cosf(a), sinf(a), 0.5f);
        glVertex3f(-0.8f + r * cosf(a), r * sinf(a), 0.0f);
    }
    glEnd();

    glPushMatrix();
    glTranslatef(1.1, -0.6, 0.0);
    glutSolidSphere(0.4, 16, 12);
    glPopMatrix();
    glFlush();
}

void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei) w, (GLsizei) h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -1.5, 1.5, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 300);
    glutCreateWindow("lines");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
