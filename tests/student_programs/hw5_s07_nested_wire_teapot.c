/* hw5 -- everything placed relative to the table with nested glPushMatrix; a wire teapot */
#include <GL/glut.h>

static GLfloat wood[] = { 0.55f, 0.35f, 0.2f, 1.0f };
static GLfloat silver[] = { 0.75f, 0.75f, 0.8f, 1.0f };
static GLfloat jade[] = { 0.3f, 0.75f, 0.5f, 1.0f };
static GLfloat ruby[] = { 0.75f, 0.1f, 0.15f, 1.0f };

void display(void)
{
    GLfloat lightPos[] = { -3.0f, 6.0f, 5.0f, 1.0f };
    int i, j;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0.0, 4.0, 7.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, lightPos);

    glPushMatrix();                         /* the table and what is on it */
    glTranslatef(0.0f, 1.2f, 0.0f);         /* the top's centre */

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, wood);
    glPushMatrix();
    glScalef(3.2f, 0.16f, 2.0f);
    glutSolidCube(1.0);
    glPopMatrix();
    for (i = -1; i <= 1; i += 2)
        for (j = -1; j <= 1; j += 2) {
            glPushMatrix();
            glTranslatef(i * 1.4f, -0.64f, j * 0.8f);
            glScalef(0.16f, 1.12f, 0.16f);
            glutSolidCube(1.0);
            glPopMatrix();
        }

    glPushMatrix();                         /* on the top: its upper face is 0.08 above the centre */
    glTranslatef(0.0f, 0.08f, 0.0f);
    glPushMatrix();
    glTranslatef(-0.8f, 0.7875f * 0.4f, 0.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, silver);
    glutWireTeapot(0.4);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.3f, 0.3f, 0.3f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, jade);
    glutSolidSphere(0.3, 30, 20);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.0f, 0.25f, -0.3f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, ruby);
    glutSolidCube(0.5);
    glPopMatrix();
    glPopMatrix();

    glPopMatrix();
    glutSwapBuffers();
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / (double)h, 1.0, 50.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(500, 400);
    glutCreateWindow("hw5");
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
