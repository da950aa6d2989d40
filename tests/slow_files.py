"""Files that take the tutor a while to read: for the tests of File > Open's worker, progress and Cancel."""

from __future__ import annotations

FACES = 400_000


def slow_scene(folder) -> str:
    """A scene with one OBJ model of FACES triangles on a grid: a second or more to read here."""
    n = int(FACES ** 0.5 / 1.4) + 2
    lines = [f"v {i % n} {i // n} {(i * 7) % 5}" for i in range(n * n)]
    faces = []
    for r in range(n - 1):
        for c in range(n - 1):
            a = r * n + c + 1
            faces += [f"f {a} {a + 1} {a + n}", f"f {a + 1} {a + n + 1} {a + n}"]
    (folder / "grid.obj").write_text("\n".join(lines + faces[:FACES]) + "\n")
    scene = folder / "grid.toml"
    scene.write_text('format = 1\n[[objects]]\nshape = "obj"\npath = "grid.obj"\n')
    return str(scene)


LOOPING_C = r"""#include <GL/glut.h>
static void display(void) { for (;;) glRotatef(1.0f, 0.0f, 0.0f, 1.0f); }
int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutCreateWindow("loop");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
"""
