/* 作业5: 桌子 + 茶壶 + 球 + 立方体
   the table top is a box drawn with GL_QUADS, the camera is glTranslatef + glRotatef */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glut.h>

static void box(float w, float h, float d)
{
    float x = w / 2, y = h / 2, z = d / 2;
    glBegin(GL_QUADS);
    glNormal3f(0, 1, 0);  glVertex3f(-x, y, -z); glVertex3f(-x, y, z); glVertex3f(x, y, z); glVertex3f(x, y, -z);
    glNormal3f(0, -1, 0); glVertex3f(-x, -y, -z); glVertex3f(x, -y, -z); glVertex3f(x, -y, z); glVertex3f(-x, -y, z);
    glNormal3f(0, 0, 1);  glVertex3f(-x, -y, z); glVertex3f(x, -y, z); glVertex3f(x, y, z); glVertex3f(-x, y, z);
    glNormal3f(0, 0, -1); glVertex3f(-x, -y, -z); glVertex3f(-x, y, -z); glVertex3f(x, y, -z); glVertex3f(x, -y, -z);
    glNormal3f(1, 0, 0);  glVertex3f(x, -y, -z); glVertex3f(x, y, -z); glVertex3f(x, y, z); glVertex3f(x, -y, z);
    glNormal3f(-1, 0, 0); glVertex3f(-x, -y, -z); glVertex3f(-x, -y, z); glVertex3f(-x, y, z); glVertex3f(-x, y, -z);
    glEnd();
}

static void material(float r, float g, float b)
{
    GLfloat a[4], d[4], s[4] = { 0.4f, 0.4f, 0.4f, 1.0f };
    a[0] = r * 0.2f; a[1] = g * 0.2f; a[2] = b * 0.2f; a[3] = 1.0f;
    d[0] = r; d[1] = g; d[2] = b; d[3] = 1.0f;
    glMaterialfv(GL_FRONT, GL_AMBIENT, a);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, d);
    glMaterialfv(GL_FRONT, GL_SPECULAR, s);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
}

static void display(void)
{
    int i;
    static const float lx[4] = { -1.2f, 1.2f, -1.2f, 1.2f }, lz[4] = { -0.7f, -0.7f, 0.7f, 0.7f };

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, -0.8f, -6.0f);    /* camera */
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-20.0f, 0.0f, 1.0f, 0.0f);

    material(0.5f, 0.3f, 0.1f);
    glPushMatrix();
    glTranslatef(0.0f, 1.0f, 0.0f);
    box(2.8f, 0.12f, 1.8f);
    glPopMatrix();
    for (i = 0; i < 4; i++) {
        glPushMatrix();
        glTranslatef(lx[i], 0.47f, lz[i]);
        box(0.1f, 0.94f, 0.1f);
        glPopMatrix();
    }

    material(0.8f, 0.8f, 0.8f);
    glPushMatrix();
    glTranslatef(-0.5f, 1.06f + 0.7875f * 0.35f, 0.2f);
    glutSolidTeapot(0.35);
    glPopMatrix();

    material(0.2f, 0.8f, 0.2f);
    glPushMatrix();
    glTranslatef(0.5f, 1.06f + 0.2f, 0.4f);
    glutSolidSphere(0.2, 30, 30);
    glPopMatrix();

    material(0.2f, 0.3f, 0.9f);
    glPushMatrix();
    glTranslatef(0.7f, 1.06f + 0.15f, -0.4f);
    glRotatef(45.0f, 0.0f, 1.0f, 0.0f);
    glutSolidCube(0.3);
    glPopMatrix();

    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, (float)w / (float)h, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    GLfloat light_position[] = { 0.0f, 0.0f, 1.0f, 0.0f };   /* a headlight: set with the identity modelview */
    GLfloat light_diffuse[] = { 1.0f, 1.0f, 1.0f, 1.0f };
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(500, 500);
    glutCreateWindow(argv[0]);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, light_diffuse);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
