/* HW5  --  Student G
 * The table top is a box I draw myself with GL_QUADS (with normals), the legs are
 * glutSolidCube, on a floor. Two lights, an orthographic camera, material arrays per object. */
#include <GL/glut.h>

static GLfloat wood_d[] = { 0.5, 0.3, 0.1, 1.0 };
static GLfloat wood_a[] = { 0.2, 0.12, 0.05, 1.0 };
static GLfloat gold_d[] = { 0.75, 0.6, 0.22, 1.0 };
static GLfloat gold_s[] = { 0.63, 0.56, 0.37, 1.0 };
static GLfloat blue_d[] = { 0.1, 0.2, 0.8, 1.0 };
static GLfloat pink_d[] = { 0.9, 0.4, 0.6, 1.0 };
static GLfloat none[] = { 0.0, 0.0, 0.0, 1.0 };
static GLfloat floor_d[] = { 0.35, 0.35, 0.4, 1.0 };

/* a box from (x0,y0,z0) to (x1,y1,z1) */
void drawBox(float x0, float y0, float z0, float x1, float y1, float z1)
{
    glBegin(GL_QUADS);
    glNormal3f(0, 1, 0);  glVertex3f(x0, y1, z0); glVertex3f(x0, y1, z1); glVertex3f(x1, y1, z1); glVertex3f(x1, y1, z0);
    glNormal3f(0, -1, 0); glVertex3f(x0, y0, z0); glVertex3f(x1, y0, z0); glVertex3f(x1, y0, z1); glVertex3f(x0, y0, z1);
    glNormal3f(0, 0, 1);  glVertex3f(x0, y0, z1); glVertex3f(x1, y0, z1); glVertex3f(x1, y1, z1); glVertex3f(x0, y1, z1);
    glNormal3f(0, 0, -1); glVertex3f(x0, y0, z0); glVertex3f(x0, y1, z0); glVertex3f(x1, y1, z0); glVertex3f(x1, y0, z0);
    glNormal3f(1, 0, 0);  glVertex3f(x1, y0, z0); glVertex3f(x1, y1, z0); glVertex3f(x1, y1, z1); glVertex3f(x1, y0, z1);
    glNormal3f(-1, 0, 0); glVertex3f(x0, y0, z0); glVertex3f(x0, y0, z1); glVertex3f(x0, y1, z1); glVertex3f(x0, y1, z0);
    glEnd();
}

void display(void)
{
    int i, j;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMaterialfv(GL_FRONT, GL_DIFFUSE, floor_d);      /* a big floor, past the window's edges */
    glBegin(GL_QUADS);
    glNormal3f(0, 1, 0);
    glVertex3f(-10, 0, -10); glVertex3f(-10, 0, 10); glVertex3f(10, 0, 10); glVertex3f(10, 0, -10);
    glEnd();

    glMaterialfv(GL_FRONT, GL_DIFFUSE, wood_d);
    glMaterialfv(GL_FRONT, GL_AMBIENT, wood_a);
    glMaterialfv(GL_FRONT, GL_SPECULAR, none);
    drawBox(-2.0, 1.4, -1.2, 2.0, 1.55, 1.2);          /* top: upper face y = 1.55 */
    for (i = -1; i <= 1; i += 2)
        for (j = -1; j <= 1; j += 2) {
            glPushMatrix();
            glTranslatef(i * 1.8, 0.7, j * 1.0);
            glScalef(0.15, 1.4, 0.15);
            glutSolidCube(1.0);
            glPopMatrix();
        }

    glMaterialfv(GL_FRONT, GL_DIFFUSE, gold_d);
    glMaterialfv(GL_FRONT, GL_SPECULAR, gold_s);
    glMaterialf(GL_FRONT, GL_SHININESS, 50.0);
    glPushMatrix();
    glTranslatef(-1.0, 1.55 + 0.7875 * 0.5, 0.2);
    glRotatef(45, 0, 1, 0);
    glutSolidTeapot(0.5);
    glPopMatrix();

    glMaterialfv(GL_FRONT, GL_DIFFUSE, blue_d);
    glPushMatrix();
    glTranslatef(0.5, 1.55 + 0.35, 0.5);
    glutSolidSphere(0.35, 30, 30);
    glPopMatrix();

    glMaterialfv(GL_FRONT, GL_DIFFUSE, pink_d);
    glPushMatrix();
    glTranslatef(1.2, 1.55 + 0.25, -0.5);
    glutSolidCube(0.5);
    glPopMatrix();

    glFlush();
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-3.5, 3.5, -3.5 * h / w, 3.5 * h / w, -20.0, 20.0);
    else
        glOrtho(-3.5 * w / h, 3.5 * w / h, -3.5, 3.5, -20.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(2.0, 3.5, 5.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0);
}

int main(int argc, char *argv[])
{
    GLfloat p0[] = { 5.0, 8.0, 5.0, 1.0 };
    GLfloat p1[] = { -5.0, 2.0, 2.0, 0.0 };
    GLfloat fill[] = { 0.3, 0.3, 0.35, 1.0 };

    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(600, 600);
    glutCreateWindow("HW5");
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glLightfv(GL_LIGHT0, GL_POSITION, p0);
    glLightfv(GL_LIGHT1, GL_POSITION, p1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, fill);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
