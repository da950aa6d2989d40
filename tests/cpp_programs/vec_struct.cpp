// A pyramid of triangles whose normals a small vector struct computes, in the style of
// course homework written in C++ (written for the tutor's tests: a struct with
// constructors and member functions, functional and C++ casts, references, overloading
// by the number of arguments, declarations anywhere, nullptr).
#include <cstdio>
#include <cmath>
#include <GL/glut.h>

struct Vec3 {
    float x, y, z;
    Vec3() : x(0), y(0), z(0) {}
    Vec3(float ax, float ay, float az) { x = ax; y = ay; z = az; }
    Vec3 minus(const Vec3 &o) const { return Vec3(x - o.x, y - o.y, z - o.z); }
    Vec3 cross(const Vec3 &o) const
    {
        return Vec3(y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x);
    }
    float length() const { return std::sqrt(x * x + y * y + z * z); }
    void normalize()
    {
        float len = length();
        if (len > 0) { x /= len; y /= len; z /= len; }
    }
};

static Vec3 apex(0.0f, 1.2f, 0.0f);
static Vec3 base[4] = { {-1, -0.6f, 1}, {1, -0.6f, 1}, {1, -0.6f, -1}, {-1, -0.6f, -1} };

void vertex(const Vec3 &v) { glVertex3f(v.x, v.y, v.z); }

void face(const Vec3 &a, const Vec3 &b, const Vec3 &c)
{
    Vec3 n = b.minus(a).cross(c.minus(a));
    n.normalize();
    glNormal3f(n.x, n.y, n.z);
    vertex(a); vertex(b); vertex(c);
}

void face(const Vec3 &a, const Vec3 &b, const Vec3 &c, const Vec3 &d)
{
    face(a, b, c);
    face(a, c, d);
}

void shift(Vec3 &v, float dy)
{
    v.y += dy;
}

void display()
{
    const char *title = nullptr;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(float(25), 1.0f, 0.0f, 0.0f);
    glRotatef(static_cast<GLfloat>(35.0), 0.0f, 1.0f, 0.0f);
    shift(apex, 0.1f);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 4; i++) {
        Vec3 &a = base[i];
        Vec3 &b = base[(i + 1) % 4];
        face(a, b, apex);
    }
    face(base[3], base[2], base[1], base[0]);
    glEnd();
    glPopMatrix();
    if (title != nullptr) printf("%s\n", title);
    glutSwapBuffers();
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -2.0 * h / w, 2.0 * h / w, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    GLfloat diffuse[] = { 0.9f, 0.6f, 0.3f, 1.0f };
    GLfloat position[] = { 1.0f, 2.0f, 3.0f, 0.0f };
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 400);
    glutCreateWindow("pyramid");
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_FLAT);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
