/* hw5: the cube stands on the floor beside the table, not on it
 * hw5_complete.c with the cube moved off the top. */
#include <GL/glut.h>

GLfloat light_pos[] = { 3.0f, 5.0f, 4.0f, 1.0f };
GLfloat white[] = { 1.0f, 1.0f, 1.0f, 1.0f };
GLfloat grey[] = { 0.2f, 0.2f, 0.2f, 1.0f };

void setMaterial(GLfloat r, GLfloat g, GLfloat b, GLfloat shine)
{
    GLfloat amb[] = { r * 0.3f, g * 0.3f, b * 0.3f, 1.0f };
    GLfloat dif[] = { r, g, b, 1.0f };
    GLfloat spe[] = { 0.5f, 0.5f, 0.5f, 1.0f };
    glMaterialfv(GL_FRONT, GL_AMBIENT, amb);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, dif);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spe);
    glMaterialf(GL_FRONT, GL_SHININESS, shine);
}

void drawTable(void)
{
    int i;
    float legX[4] = { 1.3f, -1.3f, 1.3f, -1.3f };
    float legZ[4] = { 0.8f, 0.8f, -0.8f, -0.8f };

    setMaterial(0.6f, 0.35f, 0.15f, 20.0f);
    /* top: 3 x 0.1 x 2, its upper face at y = 1.05 */
    glPushMatrix();
    glTranslatef(0.0f, 1.0f, 0.0f);
    glScalef(3.0f, 0.1f, 2.0f);
    glutSolidCube(1.0);
    glPopMatrix();
    /* four legs from the floor up to the top */
    for (i = 0; i < 4; i++) {
        glPushMatrix();
        glTranslatef(legX[i], 0.475f, legZ[i]);
        glScalef(0.12f, 0.95f, 0.12f);
        glutSolidCube(1.0);
        glPopMatrix();
    }
}

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(3.5, 3.0, 4.5, 0.0, 0.9, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);

    drawTable();

    setMaterial(0.9f, 0.7f, 0.2f, 60.0f);     /* gold teapot */
    glPushMatrix();
    glTranslatef(-0.6f, 1.2863f, 0.3f);
    glutSolidTeapot(0.3);
    glPopMatrix();

    setMaterial(0.8f, 0.1f, 0.1f, 80.0f);     /* red sphere */
    glPushMatrix();
    glTranslatef(0.5f, 1.3f, 0.2f);
    glutSolidSphere(0.25, 32, 24);
    glPopMatrix();

    setMaterial(0.1f, 0.6f, 0.3f, 10.0f);     /* green cube */
    glPushMatrix();
    glTranslatef(2.0f, 0.2f, -0.5f);
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    glutSolidCube(0.4);
    glPopMatrix();

    glutSwapBuffers();
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double) w / (double) h, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

void init(void)
{
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, grey);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(500, 500);
    glutCreateWindow("hw5");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
