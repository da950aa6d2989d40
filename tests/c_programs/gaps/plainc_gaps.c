/* import-c's plain-C gaps seen in homework (issue 22's follow-up): a bare forward declaration of a
 * structure, memset/memcpy into the material arrays, NULL passed where GLU and GLUT take a pointer.
 * Written for the project's tests; compiled with gcc and freeglut and grabbed against `tutor render`. */
#include <GL/glut.h>
#include <string.h>

struct Mat;
struct Mat { float diffuse[4]; float specular[4]; };

static const float red[4] = {0.8f, 0.2f, 0.15f, 1.0f};
static float rows[2][4] = {{0.1f, 0.1f, 0.3f, 1.0f}, {0.9f, 0.9f, 0.9f, 1.0f}};
static float ambient[4] = {0.5f, 0.5f, 0.5f, 0.5f};
static float copied[2][4];
static struct Mat mat;
static GLUquadricObj *quad;

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mat.diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat.specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    glPushMatrix();
    glTranslatef(-0.5f, 0.0f, 0.0f);
    gluSphere(quad, 0.4, 32, 16);
    glPopMatrix();
    glMaterialfv(GL_FRONT, GL_DIFFUSE, copied[0]);
    glMaterialfv(GL_FRONT, GL_SPECULAR, copied[1]);
    glTranslatef(0.5f, 0.0f, 0.0f);
    glutSolidSphere(0.4, 32, 16);
    glFlush();
}

int main(int argc, char **argv)
{
    memset(ambient, 0, sizeof(ambient));
    memcpy(mat.diffuse, red, sizeof(red));
    memset(mat.specular, 0, 4 * sizeof(float));
    memcpy(copied, rows, sizeof(rows));
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 300);
    glutCreateWindow("plain C gaps");
    quad = gluNewQuadric();
    gluQuadricCallback(quad, GLU_ERROR, NULL);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-1.0, 1.0, -0.75, 0.75, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glutDisplayFunc(display);
    glutIdleFunc(NULL);
    glutMainLoop();
    return 0;
}
