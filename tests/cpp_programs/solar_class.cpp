// A sun, a planet and a moon as objects of a small class, in the style of course homework
// written in C++ (written for the tutor's tests: a class with a constructor and member
// functions, default arguments, references, cout, <iostream>/<cmath>, bool, const sizes).
#include <iostream>
#include <cmath>
#include <GL/glut.h>
using namespace std;

const int BODIES = 3;
bool useLight = true;

class Planet {
public:
    float radius;
    float distance;
    float angle;
    GLfloat color[4];

    Planet(float r, float d, float a = 0.0f) : radius(r), distance(d)
    {
        angle = a;
        color[0] = 0.8f; color[1] = 0.8f; color[2] = 0.8f; color[3] = 1.0f;
    }

    void setColor(float r, float g, float b)
    {
        color[0] = r; color[1] = g; color[2] = b;
    }

    void draw(int slices = 32) const;
};

void Planet::draw(int slices) const
{
    GLfloat white[] = { 1.0f, 1.0f, 1.0f, 1.0f };
    glPushMatrix();
    glRotatef(angle, 0.0f, 1.0f, 0.0f);
    glTranslatef(distance, 0.0f, 0.0f);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, color);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    glutSolidSphere(radius, slices, slices / 2);
    glPopMatrix();
}

Planet sun(1.0f, 0.0f);
Planet earth(0.45f, 2.6f, 30.0f);

void orbit(float &angle, float step = 15.0f)
{
    angle = angle + step;
}

void display()
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    Planet moon(0.2f, 3.8f, -40.0f);
    moon.setColor(0.4f, 0.5f, 0.9f);
    orbit(earth.angle);
    float &moonAngle = moon.angle;
    orbit(moonAngle, static_cast<float>(BODIES) * 5.0f);
    cout << "earth at " << earth.angle << " degrees" << endl;
    sun.draw();
    earth.draw(24);
    moon.draw(int(16.5f));
    glutSwapBuffers();
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (GLdouble)w / (GLdouble)h, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 2.5, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

int main(int argc, char **argv)
{
    GLfloat position[] = { 3.0f, 5.0f, 4.0f, 0.0f };
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(480, 360);
    glutCreateWindow("solar");
    sun.setColor(1.0f, 0.7f, 0.2f);
    earth.setColor(0.2f, 0.6f, 0.3f);
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    if (useLight) {
        glLightfv(GL_LIGHT0, GL_POSITION, position);
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
    }
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
