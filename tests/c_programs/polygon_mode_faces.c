/* The tutor's own test program (tests/test_lines_points.py): glPolygonMode with a mode for each face,
   a torus and a cube with their front faces as lines and their back faces filled (two-sided lighting), then
   a sphere the other way round, then GL_FRONT_AND_BACK GL_FILL again for a last cube. */
#include <GL/glut.h>
void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_FILL);
    glPushMatrix();
    glRotatef(50.0f, 1.0f, 0.0f, 0.0f);
    glutSolidTorus(0.25, 0.6, 16, 24);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.5f, 0.5f, 0.0f);
    glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
    glutSolidCube(0.5);
    glPopMatrix();
    glPolygonMode(GL_FRONT, GL_FILL);
    glPolygonMode(GL_BACK, GL_LINE);
    glPushMatrix();
    glTranslatef(-0.55f, -0.55f, 0.0f);
    glutSolidSphere(0.3, 14, 10);
    glPopMatrix();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPushMatrix();
    glTranslatef(0.6f, -0.6f, 0.0f);
    glRotatef(20.0f, 0.0f, 1.0f, 1.0f);
    glutSolidCube(0.3);
    glPopMatrix();
    glutSwapBuffers();
}
int main(int argc, char **argv)
{
    GLfloat pos[] = {1.0f, 1.0f, 2.0f, 0.0f};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(300, 300);
    glutCreateWindow("polygon mode per face");
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glEnable(GL_DEPTH_TEST);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
