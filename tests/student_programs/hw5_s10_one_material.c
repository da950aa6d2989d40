/* hw5: one material set once in init, for everything (the student never changes it) */
#include <GL/glut.h>

void display(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(3.5, 3.0, 4.5, 0.0, 0.9, 0.0, 0.0, 1.0, 0.0);

    glPushMatrix();
    glTranslatef(0.0f, 1.0f, 0.0f);
    glScalef(3.0f, 0.1f, 2.0f);
    glutSolidCube(1.0);
    glPopMatrix();
    for (i = 0; i < 4; i++) {
        glPushMatrix();
        glTranslatef(i % 2 ? 1.3f : -1.3f, 0.475f, i < 2 ? 0.8f : -0.8f);
        glScalef(0.12f, 0.95f, 0.12f);
        glutSolidCube(1.0);
        glPopMatrix();
    }
    glPushMatrix();
    glTranslatef(-0.6f, 1.05f + 0.7875f * 0.3f, 0.3f);
    glutSolidTeapot(0.3);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.5f, 1.3f, 0.2f);
    glutSolidSphere(0.25, 32, 24);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.6f, 1.25f, -0.5f);
    glutSolidCube(0.4);
    glPopMatrix();
    glutSwapBuffers();
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / (double)h, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    GLfloat pos[] = { 3.0f, 5.0f, 4.0f, 0.0f };
    GLfloat dif[] = { 0.7f, 0.5f, 0.3f, 1.0f };
    GLfloat amb[] = { 0.2f, 0.15f, 0.1f, 1.0f };
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(500, 500);
    glutCreateWindow("hw5");
    glMaterialfv(GL_FRONT, GL_DIFFUSE, dif);
    glMaterialfv(GL_FRONT, GL_AMBIENT, amb);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
