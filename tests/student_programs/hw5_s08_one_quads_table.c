/* hw5: the whole table (top and four legs) is one glBegin(GL_QUADS) ... glEnd */
#include <GL/glut.h>

void cuboid(float x0, float y0, float z0, float x1, float y1, float z1)
{
    /* six faces of an axis-aligned box, inside the caller's glBegin(GL_QUADS) */
    glNormal3f(0, 1, 0);  glVertex3f(x0, y1, z0); glVertex3f(x0, y1, z1); glVertex3f(x1, y1, z1); glVertex3f(x1, y1, z0);
    glNormal3f(0, -1, 0); glVertex3f(x0, y0, z0); glVertex3f(x1, y0, z0); glVertex3f(x1, y0, z1); glVertex3f(x0, y0, z1);
    glNormal3f(0, 0, 1);  glVertex3f(x0, y0, z1); glVertex3f(x1, y0, z1); glVertex3f(x1, y1, z1); glVertex3f(x0, y1, z1);
    glNormal3f(0, 0, -1); glVertex3f(x0, y0, z0); glVertex3f(x0, y1, z0); glVertex3f(x1, y1, z0); glVertex3f(x1, y0, z0);
    glNormal3f(1, 0, 0);  glVertex3f(x1, y0, z0); glVertex3f(x1, y1, z0); glVertex3f(x1, y1, z1); glVertex3f(x1, y0, z1);
    glNormal3f(-1, 0, 0); glVertex3f(x0, y0, z0); glVertex3f(x0, y0, z1); glVertex3f(x0, y1, z1); glVertex3f(x0, y1, z0);
}

void table(void)
{
    GLfloat brown[] = { 0.5f, 0.3f, 0.15f, 1.0f };
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, brown);
    glBegin(GL_QUADS);
    cuboid(-1.5f, 0.9f, -1.0f, 1.5f, 1.0f, 1.0f);        /* top */
    cuboid(-1.4f, 0.0f, -0.9f, -1.3f, 0.9f, -0.8f);      /* legs */
    cuboid(1.3f, 0.0f, -0.9f, 1.4f, 0.9f, -0.8f);
    cuboid(-1.4f, 0.0f, 0.8f, -1.3f, 0.9f, 0.9f);
    cuboid(1.3f, 0.0f, 0.8f, 1.4f, 0.9f, 0.9f);
    glEnd();
}

void display(void)
{
    GLfloat pos[] = { 2.0f, 5.0f, 5.0f, 1.0f };
    GLfloat gold[] = { 0.8f, 0.65f, 0.2f, 1.0f }, blue[] = { 0.2f, 0.3f, 0.85f, 1.0f }, green[] = { 0.2f, 0.7f, 0.3f, 1.0f };

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(3.0, 3.2, 4.5, 0.0, 0.9, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);

    table();

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, gold);
    glPushMatrix();
    glTranslatef(-0.6f, 1.0f + 0.7875f * 0.3f, 0.2f);
    glutSolidTeapot(0.3);
    glPopMatrix();

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue);
    glPushMatrix();
    glTranslatef(0.4f, 1.25f, 0.3f);
    glutSolidSphere(0.25, 32, 16);
    glPopMatrix();

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, green);
    glPushMatrix();
    glTranslatef(0.7f, 1.2f, -0.5f);
    glutSolidCube(0.4);
    glPopMatrix();

    glutSwapBuffers();
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / h, 0.5, 30.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(500, 500);
    glutCreateWindow("hw5");
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
