/* The tutor's own test program (tests/test_glu_shapes.py): GLU quadrics of each kind and glRect, lit. */
#include <GL/glut.h>
GLUquadric *q, *q2;
void display(void)
{
    GLfloat a[2] = {-0.9f, -0.9f}, b[2] = {-0.6f, -0.5f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glTranslatef(-0.5f, 0.4f, 0.0f);
    gluSphere(q, 0.35, 18, 9);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.4f, 0.3f, 0.0f);
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
    gluCylinder(q2, 0.3, 0.1, 0.6, 12, 2);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.3f, -0.5f, 0.0f);
    gluPartialDisk(q, 0.1, 0.35, 16, 2, 20.0, 250.0);
    glPopMatrix();
    glNormal3f(0.0f, 0.0f, 1.0f);
    glRectfv(a, b);
    glRectf(-0.4f, -0.9f, -0.1f, -0.6f);
    glutSwapBuffers();
}
int main(int argc, char **argv)
{
    GLfloat pos[] = {1.0f, 1.0f, 2.0f, 0.0f};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(300, 300);
    glutCreateWindow("quadrics");
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glEnable(GL_DEPTH_TEST);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    q = gluNewQuadric();
    q2 = gluNewQuadric();
    gluQuadricNormals(q2, GLU_FLAT);
    gluQuadricOrientation(q2, GLU_OUTSIDE);
    gluQuadricDrawStyle(q, GLU_FILL);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
