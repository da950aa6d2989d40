/* hw5  glOrtho camera that keeps the aspect when the window is 800 x 600 */
#include <GL/glut.h>

void material(GLfloat r, GLfloat g, GLfloat b)
{
    GLfloat amb[4] = { 0.2f * r, 0.2f * g, 0.2f * b, 1.0f };
    GLfloat dif[4] = { r, g, b, 1.0f };
    GLfloat spe[4] = { 0.3f, 0.3f, 0.3f, 1.0f };
    glMaterialfv(GL_FRONT, GL_AMBIENT, amb);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, dif);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spe);
    glMaterialf(GL_FRONT, GL_SHININESS, 16.0f);
}

void leg(GLfloat x, GLfloat z)
{
    glPushMatrix();
    glTranslatef(x, -1.0f, z);
    glScalef(0.2f, 2.0f, 0.2f);
    glutSolidCube(1.0f);
    glPopMatrix();
}

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(4.0, 4.0, 8.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    material(0.7f, 0.45f, 0.25f);
    glPushMatrix();
    glScalef(5.0f, 0.2f, 3.0f);
    glutSolidCube(1.0f);
    glPopMatrix();
    leg(2.2f, 1.2f); leg(-2.2f, 1.2f); leg(2.2f, -1.2f); leg(-2.2f, -1.2f);

    material(0.85f, 0.85f, 0.2f);
    glPushMatrix();
    glTranslatef(-1.3f, 0.1f + 0.7875f * 0.6f, 0.2f);
    glutSolidTeapot(0.6f);
    glPopMatrix();

    material(0.2f, 0.6f, 0.85f);
    glPushMatrix();
    glTranslatef(0.5f, 0.1f + 0.5f, 0.5f);
    glutSolidSphere(0.5f, 32, 32);
    glPopMatrix();

    material(0.85f, 0.25f, 0.3f);
    glPushMatrix();
    glTranslatef(1.6f, 0.1f + 0.4f, -0.6f);
    glutSolidCube(0.8f);
    glPopMatrix();

    glutSwapBuffers();
}

void reshape(int w, int h)
{
    GLfloat aspect = (GLfloat)w / (GLfloat)h;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w >= h)
        glOrtho(-4.0 * aspect, 4.0 * aspect, -4.0, 4.0, -20.0, 20.0);
    else
        glOrtho(-4.0, 4.0, -4.0 / aspect, 4.0 / aspect, -20.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    GLfloat pos[] = { 1.0f, 1.0f, 1.0f, 0.0f };
    GLfloat amb[] = { 0.3f, 0.3f, 0.3f, 1.0f };
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(800, 600);
    glutCreateWindow("hw5");
    glClearColor(0.3f, 0.3f, 0.35f, 1.0f);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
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
