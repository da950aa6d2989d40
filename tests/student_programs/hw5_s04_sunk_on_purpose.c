/* hw5 - every object sunk 0.01 into the top on purpose, so no gap shows between them */
#include <GL/glut.h>

#define TOP 0.75f      /* the top's upper face */
#define SINK 0.01f

void mat(float r, float g, float b)
{
    float d[] = { r, g, b, 1.0f };
    float a[] = { r / 4, g / 4, b / 4, 1.0f };
    glMaterialfv(GL_FRONT, GL_DIFFUSE, d);
    glMaterialfv(GL_FRONT, GL_AMBIENT, a);
}

void display(void)
{
    float light[] = { -2.0f, 4.0f, 4.0f, 1.0f };
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(2.5, 2.5, 4.0, 0.0, 0.6, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);

    mat(0.7f, 0.5f, 0.3f);
    glPushMatrix();
    glTranslatef(0.0f, 0.7f, 0.0f);
    glScalef(2.0f, 0.1f, 1.4f);
    glutSolidCube(1.0);
    glPopMatrix();
    glPushMatrix(); glTranslatef(0.9f, 0.325f, 0.6f); glScalef(0.1f, 0.65f, 0.1f); glutSolidCube(1.0); glPopMatrix();
    glPushMatrix(); glTranslatef(-0.9f, 0.325f, 0.6f); glScalef(0.1f, 0.65f, 0.1f); glutSolidCube(1.0); glPopMatrix();
    glPushMatrix(); glTranslatef(0.9f, 0.325f, -0.6f); glScalef(0.1f, 0.65f, 0.1f); glutSolidCube(1.0); glPopMatrix();
    glPushMatrix(); glTranslatef(-0.9f, 0.325f, -0.6f); glScalef(0.1f, 0.65f, 0.1f); glutSolidCube(1.0); glPopMatrix();

    mat(0.9f, 0.8f, 0.3f);
    glPushMatrix();
    glTranslatef(-0.45f, TOP - SINK + 0.7875f * 0.25f, 0.1f);
    glutSolidTeapot(0.25);
    glPopMatrix();

    mat(0.8f, 0.2f, 0.6f);
    glPushMatrix();
    glTranslatef(0.3f, TOP - SINK + 0.18f, 0.3f);
    glutSolidSphere(0.18, 24, 24);
    glPopMatrix();

    mat(0.3f, 0.7f, 0.8f);
    glPushMatrix();
    glTranslatef(0.55f, TOP - SINK + 0.125f, -0.3f);
    glutSolidCube(0.25);
    glPopMatrix();

    glutSwapBuffers();
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45, (double)w / h, 0.5, 20);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(500, 500);
    glutCreateWindow("hw5");
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
