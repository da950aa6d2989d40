/* hw5  gluCylinder legs, gluSphere, glColorMaterial */
#include <GL/glut.h>

GLUquadricObj *quad;

void drawLeg(float x, float z)
{
    glPushMatrix();
    glTranslatef(x, 0.0f, z);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);   /* gluCylinder grows along z: stand it up */
    gluCylinder(quad, 0.08, 0.08, 1.0, 16, 1);
    glPopMatrix();
}

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0.0, 3.0, 5.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0);

    /* table */
    glColor3f(0.6f, 0.4f, 0.2f);
    glPushMatrix();
    glTranslatef(0.0f, 1.05f, 0.0f);
    glScalef(2.6f, 0.1f, 1.6f);
    glutSolidCube(1.0);
    glPopMatrix();
    drawLeg(1.1f, 0.6f);
    drawLeg(-1.1f, 0.6f);
    drawLeg(1.1f, -0.6f);
    drawLeg(-1.1f, -0.6f);

    /* teapot */
    glColor3f(0.9f, 0.9f, 0.3f);
    glPushMatrix();
    glTranslatef(-0.6f, 1.1f + 0.7875f * 0.3f, 0.0f);
    glutSolidTeapot(0.3);
    glPopMatrix();

    /* sphere */
    glColor3f(0.2f, 0.5f, 0.9f);
    glPushMatrix();
    glTranslatef(0.3f, 1.1f + 0.25f, 0.2f);
    gluSphere(quad, 0.25, 32, 32);
    glPopMatrix();

    /* cube */
    glColor3f(0.9f, 0.3f, 0.3f);
    glPushMatrix();
    glTranslatef(0.8f, 1.1f + 0.2f, -0.3f);
    glutSolidCube(0.4);
    glPopMatrix();

    glFlush();
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / h, 0.1, 100.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    GLfloat pos[] = { 2.0f, 4.0f, 3.0f, 0.0f };
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(640, 480);
    glutCreateWindow("hw5");
    quad = gluNewQuadric();
    gluQuadricNormals(quad, GLU_SMOOTH);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_DEPTH_TEST);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
