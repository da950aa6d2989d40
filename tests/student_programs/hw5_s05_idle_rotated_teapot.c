/* hw5: the objects turn on the table (glutIdleFunc); the teapot is turned to show its spout */
#include <GL/glut.h>

float angle = 0.0f;

void setColor(float r, float g, float b)
{
    GLfloat c[] = { r, g, b, 1.0f };
    GLfloat s[] = { 0.6f, 0.6f, 0.6f, 1.0f };
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, c);
    glMaterialfv(GL_FRONT, GL_SPECULAR, s);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
}

void drawTable(void)
{
    setColor(0.45f, 0.3f, 0.2f);
    glPushMatrix();
    glScalef(3.0f, 0.15f, 3.0f);
    glutSolidCube(1.0);          /* top: y from -0.075 to 0.075 */
    glPopMatrix();

    glPushMatrix(); glTranslatef(1.3f, -0.6f, 1.3f);   glScalef(0.15f, 1.05f, 0.15f); glutSolidCube(1.0); glPopMatrix();
    glPushMatrix(); glTranslatef(-1.3f, -0.6f, 1.3f);  glScalef(0.15f, 1.05f, 0.15f); glutSolidCube(1.0); glPopMatrix();
    glPushMatrix(); glTranslatef(1.3f, -0.6f, -1.3f);  glScalef(0.15f, 1.05f, 0.15f); glutSolidCube(1.0); glPopMatrix();
    glPushMatrix(); glTranslatef(-1.3f, -0.6f, -1.3f); glScalef(0.15f, 1.05f, 0.15f); glutSolidCube(1.0); glPopMatrix();
}

void display(void)
{
    GLfloat pos[] = { 3.0f, 5.0f, 2.0f, 1.0f };
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 3.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);

    glPushMatrix();
    glRotatef(angle, 0.0f, 1.0f, 0.0f);
    drawTable();

    setColor(0.8f, 0.75f, 0.7f);
    glPushMatrix();
    glTranslatef(-0.7f, 0.075f + 0.7875f * 0.4f, 0.3f);
    glRotatef(-60.0f, 0.0f, 1.0f, 0.0f);
    glutSolidTeapot(0.4);
    glPopMatrix();

    setColor(0.9f, 0.5f, 0.1f);
    glPushMatrix();
    glTranslatef(0.6f, 0.075f + 0.3f, 0.6f);
    glutSolidSphere(0.3, 36, 18);
    glPopMatrix();

    setColor(0.3f, 0.4f, 0.8f);
    glPushMatrix();
    glTranslatef(0.5f, 0.075f + 0.25f, -0.7f);
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
    glutSolidCube(0.5);
    glPopMatrix();
    glPopMatrix();

    glutSwapBuffers();
}

void idle(void)
{
    angle += 0.5f;
    if (angle > 360.0f) angle -= 360.0f;
    glutPostRedisplay();
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (GLdouble)w / (GLdouble)h, 1.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(500, 500);
    glutCreateWindow("hw5 rotating");
    glClearColor(0.9f, 0.9f, 0.9f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
