/* Wire solids beside a solid one, lit, and a torus drawn with glPolygonMode(GL_LINE)
 * (written for the tutor's tests). */
#include <GL/glut.h>

void init(void)
{
    GLfloat light_position[] = { 1.0, 1.0, 1.0, 0.0 };
    GLfloat mat_diffuse[] = { 0.9, 0.7, 0.3, 1.0 };

    glClearColor(0.0, 0.0, 0.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
}

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glTranslatef(-1.6, 0.9, 0.0);
    glRotatef(70.0, 1.0, 0.0, 0.0);
    glutWireSphere(0.7, 14, 9);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.0, 0.9, 0.0);
    glRotatef(25.0, 1.0, 1.0, 0.0);
    glutWireCube(1.0);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.6, 0.9, 0.0);
    glutWireTeapot(0.55);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(-1.6, -0.9, 0.0);
    glRotatef(-60.0, 1.0, 0.0, 0.0);
    glutWireCone(0.6, 1.1, 10, 4);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.0, -0.9, 0.0);
    glRotatef(40.0, 1.0, 0.0, 0.0);
    glutWireTorus(0.15, 0.5, 8, 14);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.6, -0.9, 0.0);
    glRotatef(40.0, 1.0, 0.0, 0.0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glutSolidTorus(0.15, 0.5, 8, 14);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.0, 0.0, -1.0);
    glScalef(0.3, 0.3, 0.3);
    glutWireDodecahedron();
    glPopMatrix();
    glFlush();
}

void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei) w, (GLsizei) h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.5, 2.5, -1.8, 1.8, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(500, 360);
    glutCreateWindow("wire solids and GL_LINE");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
