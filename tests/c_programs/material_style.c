/* Twelve spheres, three rows of four, each with its own mix of ambient, diffuse,
 * specular and emission, in the style of the red book's material.c (written for
 * the tutor's tests).  The window is wider than tall. */
#include <stdlib.h>
#include <GL/glut.h>

#define ROWS 3
#define COLS 4

GLfloat no_mat[] = { 0.0, 0.0, 0.0, 1.0 };
GLfloat mat_ambient[] = { 0.7, 0.7, 0.7, 1.0 };
GLfloat mat_ambient_color[] = { 0.8, 0.8, 0.2, 1.0 };
GLfloat mat_diffuse[] = { 0.1, 0.5, 0.8, 1.0 };
GLfloat mat_specular[] = { 1.0, 1.0, 1.0, 1.0 };
GLfloat no_shininess[] = { 0.0 };
GLfloat low_shininess[] = { 5.0 };
GLfloat high_shininess[] = { 100.0 };
GLfloat mat_emission[] = { 0.3, 0.2, 0.2, 0.0 };

void init(void)
{
    GLfloat ambient[] = { 0.0, 0.0, 0.0, 1.0 };
    GLfloat diffuse[] = { 1.0, 1.0, 1.0, 1.0 };
    GLfloat position[] = { 0.0, 3.0, 2.0, 0.0 };
    GLfloat lmodel_ambient[] = { 0.4, 0.4, 0.4, 1.0 };
    GLfloat local_view[] = { 0.0 };

    glClearColor(0.0, 0.1, 0.1, 0.0);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);

    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lmodel_ambient);
    glLightModelfv(GL_LIGHT_MODEL_LOCAL_VIEWER, local_view);

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
}

static void sphere_at(int row, int col)
{
    float x = -3.75 + 2.5 * col;
    float y = 3.0 - 3.0 * row;

    glPushMatrix();
    glTranslatef(x, y, 0.0);
    glMaterialfv(GL_FRONT, GL_AMBIENT, row == 0 ? no_mat : (row == 1 ? mat_ambient : mat_ambient_color));
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse);
    if (col == 0) {
        glMaterialfv(GL_FRONT, GL_SPECULAR, no_mat);
        glMaterialfv(GL_FRONT, GL_SHININESS, no_shininess);
    } else {
        glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
        glMaterialfv(GL_FRONT, GL_SHININESS, col == 1 ? low_shininess : high_shininess);
    }
    glMaterialfv(GL_FRONT, GL_EMISSION, col == 3 ? mat_emission : no_mat);
    glutSolidSphere(1.0, 24, 20);
    glPopMatrix();
}

void display(void)
{
    int row, col;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (row = 0; row < ROWS; row++)
        for (col = 0; col < COLS; col++)
            sphere_at(row, col);
    glFlush();
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= (h * 2))
        glOrtho(-6.0, 6.0, -3.0 * ((GLfloat) h * 2) / (GLfloat) w,
                3.0 * ((GLfloat) h * 2) / (GLfloat) w, -10.0, 10.0);
    else
        glOrtho(-6.0 * (GLfloat) w / ((GLfloat) h * 2),
                6.0 * (GLfloat) w / ((GLfloat) h * 2), -3.0, 3.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(600, 450);
    glutCreateWindow("material");
    init();
    glutReshapeFunc(reshape);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
