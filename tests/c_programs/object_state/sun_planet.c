/* A sun drawn unlit with glColor beside a lit planet and its moon, the light at the sun
 * (written for the tutor's tests, in the style of the red book's planet.c). */
#include <GL/glut.h>

void init(void)
{
    GLfloat light_position[] = { 0.0, 0.0, 0.0, 1.0 };
    GLfloat light_diffuse[] = { 1.0, 0.9, 0.7, 1.0 };
    GLfloat planet_diffuse[] = { 0.2, 0.4, 0.9, 1.0 };

    glClearColor(0.0, 0.0, 0.0, 0.0);
    glShadeModel(GL_SMOOTH);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, light_diffuse);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, planet_diffuse);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    (void) light_position;
}

void display(void)
{
    GLfloat light_position[] = { 0.0, 0.0, 0.0, 1.0 };

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0.0, 2.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);

    glDisable(GL_LIGHTING);
    glColor3f(1.0, 0.8, 0.1);
    glutSolidSphere(0.8, 24, 16);            /* the sun */

    glEnable(GL_LIGHTING);
    glPushMatrix();
    glRotatef(30.0, 0.0, 1.0, 0.0);
    glTranslatef(2.0, 0.0, 0.0);
    glutSolidSphere(0.35, 20, 12);           /* the planet */
    glTranslatef(0.6, 0.0, 0.0);
    glutSolidSphere(0.1, 12, 8);             /* its moon */
    glPopMatrix();
    glutSwapBuffers();
}

void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei) w, (GLsizei) h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, (GLfloat) w / (GLfloat) h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 300);
    glutCreateWindow("sun and planet");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
