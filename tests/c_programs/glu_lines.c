/* The tutor's own test program (tests/test_lines_points.py): GLU quadrics drawn with gluQuadricDrawStyle
   GLU_LINE, GLU_SILHOUETTE and GLU_POINT, lit, beside a filled one (the style goes back to GLU_FILL). */
#include <GL/glut.h>
GLUquadric *q, *q2, *q3;
void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glTranslatef(-0.45f, 0.45f, 0.0f);
    glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
    gluSphere(q, 0.4, 16, 10);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.45f, 0.35f, 0.0f);
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
    gluCylinder(q2, 0.3, 0.1, 0.6, 12, 3);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(-0.45f, -0.5f, 0.0f);
    gluPartialDisk(q2, 0.1, 0.35, 10, 2, 20.0, 250.0);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.45f, -0.5f, 0.0f);
    gluDisk(q3, 0.0, 0.35, 12, 3);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.0f, 0.6f, 0.2f);
    gluQuadricDrawStyle(q3, GLU_POINT);
    gluQuadricNormals(q3, GLU_SMOOTH);
    gluSphere(q3, 0.25, 14, 9);
    gluQuadricDrawStyle(q3, GLU_LINE);
    gluQuadricNormals(q3, GLU_NONE);
    glTranslatef(0.0f, -0.3f, 0.0f);
    glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
    gluQuadricDrawStyle(q2, GLU_POINT);
    gluCylinder(q2, 0.1, 0.15, 0.2, 9, 2);
    gluQuadricDrawStyle(q2, GLU_SILHOUETTE);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.0f, -0.05f, 0.0f);
    gluQuadricDrawStyle(q, GLU_FILL);
    gluSphere(q, 0.15, 12, 8);
    gluQuadricDrawStyle(q, GLU_LINE);
    glPopMatrix();
    glutSwapBuffers();
}
int main(int argc, char **argv)
{
    GLfloat pos[] = {1.0f, 1.0f, 2.0f, 0.0f};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(300, 300);
    glutCreateWindow("quadric lines");
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glEnable(GL_DEPTH_TEST);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    q = gluNewQuadric();
    q2 = gluNewQuadric();
    q3 = gluNewQuadric();
    gluQuadricDrawStyle(q, GLU_LINE);
    gluQuadricDrawStyle(q2, GLU_SILHOUETTE);
    gluQuadricDrawStyle(q3, GLU_LINE);
    gluQuadricNormals(q3, GLU_NONE);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
