"""The lessons: the lecture's order as a path through the tutor.

Each lesson cites the heading of the lecture slide it teaches (the lecture's own
words, kept in Chinese in both languages: it is a citation), opens a scene (a
preset, or an exercise's starting scene: ``exercise:NAME``), gives 2 to 4
"try this" steps, each naming the field whose number (or switch) the window
highlights, and says what to observe at a chosen pixel, where the window points
the "Why this color" inspector.

Texts are English, marked with ``N_`` for the catalog and translated with
``_`` where they are shown (``tutor/lessons/zh_CN.po`` has the Chinese).
No GL, no imgui here.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..i18n import N_


@dataclass(frozen=True)
class Step:
    text: str
    field: str  # the scene field whose widget is highlighted


@dataclass(frozen=True)
class Lesson:
    number: int
    title: str
    slide: str  # the heading of the lecture slide, as the lecture writes it
    text: str
    scene: str  # a preset name, or "exercise:NAME" (that exercise's starting scene)
    steps: tuple[Step, ...]
    observe: str
    pick: tuple[float, float]  # where the inspector looks: (u, v) across the screen view, v down


LESSONS: tuple[Lesson, ...] = (
    Lesson(1, N_("Normals"), "1、定义法向量 / 注意：", N_(
        "OpenGL lights a vertex from its normal. The equation assumes unit normals, and a glScale in the "
        "modelview matrix scales them too. This sphere of radius 2 is drawn with glScalef(0.5, 0.5, 0.5): "
        "its normals come out twice as long and the lighting saturates."),
        "fails-normalize",
        (Step(N_("Switch GL_NORMALIZE on in the editors: the sphere looks as a unit sphere should."), "state.normalize"),
         Step(N_("Switch it off again and drag the light's diffuse red: with normals too long, small changes clip at 1."),
              "lights[0].diffuse[0]"),
         Step(N_("Drag GL_SHININESS: with long normals (N.H > 1) the highlight swells instead of shrinking."),
              "objects[0].material.shininess")),
        N_("In the inspector, N.L at the picked point is above 1 while GL_NORMALIZE is off."), (0.5, 0.5)),
    Lesson(2, N_("A directional light"), "光源类型：平行光源 / 光源的颜色与强度", N_(
        "GL_POSITION with w = 0 is a direction: the light comes from (x, y, z), infinitely far, like the sun. "
        "Its rays are parallel and it does not fade with distance. GL_DIFFUSE is what we call the light's color; "
        "GL_SPECULAR colors the highlight."),
        "light",
        (Step(N_("Drag the position's x: the lit side turns, the sphere does not move."), "lights[0].position[0]"),
         Step(N_("Drag the position's z to a negative value: the light comes from behind."), "lights[0].position[2]"),
         Step(N_("Drag GL_DIFFUSE's green down: the lit side turns magenta, the highlight stays white."),
              "lights[0].diffuse[1]")),
        N_("At the picked point the inspector's attenuation is 1 whatever you do: a directional light never fades."),
        (0.6, 0.4)),
    Lesson(3, N_("A point light"), "设置点光源", N_(
        "With w = 1, GL_POSITION is a place: the light shines from (x, y, z) in every direction, like a bulb. "
        "The direction to the light now changes from vertex to vertex."),
        "exercise:light-w",
        (Step(N_("Drag GL_POSITION's w from 0 to 1: the same numbers now place a bulb close to the sphere."),
              "lights[0].position[3]"),
         Step(N_("Drag the position's y: the bright spot follows the bulb."), "lights[0].position[1]"),
         Step(N_("Drag the position's z toward the sphere: the lit area shrinks as the bulb comes close."),
              "lights[0].position[2]")),
        N_("With w = 1 the inspector's L differs from point to point; with w = 0 it is the same everywhere."),
        (0.5, 0.35)),
    Lesson(4, N_("A spot light"), "设置聚光灯", N_(
        "A positional light with GL_SPOT_CUTOFF below 180 lights only a cone around GL_SPOT_DIRECTION; "
        "the cutoff is half the cone's angle (0..90). GL_SPOT_EXPONENT concentrates the light toward the axis."),
        "spotlight",
        (Step(N_("Drag GL_SPOT_CUTOFF: the pool of light on the floor grows and shrinks."), "lights[0].spot_cutoff"),
         Step(N_("Drag GL_SPOT_EXPONENT up: the pool's edge softens, its center stays bright."),
              "lights[0].spot_exponent"),
         Step(N_("Drag GL_SPOT_DIRECTION's x: the cone swings across the floor."), "lights[0].spot_direction[0]")),
        N_("The inspector's spot factor is 0 outside the cone and (-L.D)^exponent inside."), (0.5, 0.7)),
    Lesson(5, N_("Attenuation"), "光的衰减", N_(
        "A positional light can fade with distance d: its ambient, diffuse and specular are multiplied by "
        "1 / (k_c + k_l d + k_q d^2). By default k_c = 1 and the others 0: no fading. Directional lights and the "
        "global ambient never fade."),
        "exercise:attenuation",
        (Step(N_("Drag GL_LINEAR_ATTENUATION up: the far floor darkens first."), "lights[0].linear_attenuation"),
         Step(N_("Drag GL_QUADRATIC_ATTENUATION up: the light now falls off with d squared, as real light does."),
              "lights[0].quadratic_attenuation"),
         Step(N_("Drag GL_CONSTANT_ATTENUATION below 1: everything near the bulb brightens."),
              "lights[0].constant_attenuation")),
        N_("The inspector shows the attenuation factor at the picked point of the floor."), (0.5, 0.8)),
    Lesson(6, N_("Where the light is: glLightfv and gluLookAt"), "控制光源的位置", N_(
        "GL_POSITION is transformed by the modelview matrix current when glLightfv is called. Called after "
        "gluLookAt, the light is fixed in the world; called before it, the light is fixed to the eye and moves "
        "with the camera (Nate Robins' Light Positioning tutor)."),
        "lightposition",
        (Step(N_("Drag the camera's eye x: the lit side stays put on the sphere."), "camera.look_at.eye[0]"),
         Step(N_("Click the frame button above the code (before gluLookAt), then drag the eye again: the light "
                 "moves with you."), "lights[0].frame"),
         Step(N_("Drag the light position's x: in either frame the light moves, but in different coordinates."),
              "lights[0].position[0]")),
        N_("The inspector's L at the picked point changes when you switch the frame."), (0.5, 0.5)),
    Lesson(7, N_("The light model"), "3、设定光照模型属性 / 全局环境光 / 观察点的位置设定", N_(
        "glLightModel sets what is not one light's: GL_LIGHT_MODEL_AMBIENT, a global ambient added to every "
        "lit vertex as material ambient x this color; GL_LIGHT_MODEL_LOCAL_VIEWER, whether the highlight is "
        "computed from the real eye position; and two-sided lighting (lesson 12)."),
        "exercise:local-viewer",
        (Step(N_("Drag GL_LIGHT_MODEL_AMBIENT's blue up: the whole floor turns bluish, even where no light falls."),
              "light_model.ambient[2]"),
         Step(N_("Switch local viewer on in the editors: the flat floor's uniform sheen becomes a highlight."),
              "light_model.local_viewer"),
         Step(N_("Drag the light position's z: with a local viewer the highlight slides across the floor."),
              "lights[0].position[2]")),
        N_("The inspector's N.H varies over the floor only with a local viewer."), (0.5, 0.75)),
    Lesson(8, N_("Materials"), "4、定义物体的材质 / 镜面反射光颜色 / 发光颜色", N_(
        "glMaterialfv sets how a surface reflects each kind of light: GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR and "
        "GL_SHININESS (0..128: higher is a smaller, sharper highlight), and GL_EMISSION, light the surface gives "
        "off itself. The redbook's teapots.c lists 24 materials (gold, jade, ruby...)."),
        "lightmaterial",
        (Step(N_("Drag GL_SHININESS: the highlight shrinks as it grows."), "objects[0].material.shininess"),
         Step(N_("Drag the material's GL_SPECULAR red: the highlight takes the color."),
              "objects[0].material.specular[0]"),
         Step(N_("Drag GL_EMISSION's green: the torus glows green everywhere, lit or not."),
              "objects[0].material.emission[1]"),
         Step(N_("Drag GL_DIFFUSE's blue: the lit side's color changes, the highlight does not."),
              "objects[0].material.diffuse[2]")),
        N_("Each material color appears in the inspector as its own term: ambient, diffuse, specular, emission."),
        (0.5, 0.3)),
    Lesson(9, N_("The reflection equation"), "OpenGL 的反射计算公式", N_(
        "A lit vertex's color is emission + global ambient x material ambient + for each light: attenuation x "
        "spot x (ambient + max(L.N, 0) x diffuse + max(H.N, 0)^shininess x specular), each a light color times "
        "a material color. The term pictures (the screen view's \"show\" menu) draw one term at a time."),
        "exercise:equation-terms",
        (Step(N_("Show \"ambient only\" and drag the material's GL_AMBIENT red: only that picture changes."),
              "objects[0].material.ambient[0]"),
         Step(N_("Show \"diffuse only\" and drag GL_DIFFUSE's green."), "objects[0].material.diffuse[1]"),
         Step(N_("Show \"specular only\" and drag GL_SPECULAR's blue."), "objects[0].material.specular[2]")),
        N_("The inspector lists every term of the equation at the picked point; they add up to the color."),
        (0.55, 0.4)),
    Lesson(10, N_("Flat and smooth shading"), "设定着色方法", N_(
        "glShadeModel(GL_FLAT) gives each triangle one color (its last vertex's); GL_SMOOTH (Gouraud) "
        "interpolates the vertices' colors across it. Either way the equation runs at the vertices only; the "
        "tutor's per-pixel choice (Phong shading) runs it at every pixel."),
        "fails-facets",
        (Step(N_("Switch the shading to smooth in the editors: the facets blend."), "state.shading"),
         Step(N_("Drag GL_SHININESS up with smooth shading: a small highlight between vertices is lost."),
              "objects[0].material.shininess"),
         Step(N_("Drag the light's x: flat facets jump from one color to the next."), "lights[0].position[0]")),
        N_("The inspector's color is the provoking vertex's under GL_FLAT."), (0.5, 0.5)),
    Lesson(11, N_("Color material"), "物体材质的简易设定方式", N_(
        "With glEnable(GL_COLOR_MATERIAL), glColor sets the material color glColorMaterial names (GL_AMBIENT, "
        "GL_DIFFUSE, GL_SPECULAR, GL_EMISSION or GL_AMBIENT_AND_DIFFUSE, the default) instead of glMaterial."),
        "exercise:color-material",
        (Step(N_("Choose the mode ambient_and_diffuse in the editors: glColor now colors the whole sphere."),
              "state.color_material.mode"),
         Step(N_("Drag glColor's red: the material follows it."), "objects[0].color[0]"),
         Step(N_("Choose the mode specular: glColor now colors only the highlight."), "state.color_material.mode")),
        N_("The inspector's material colors follow glColor for the mode chosen."), (0.5, 0.45)),
    Lesson(12, N_("Two-sided lighting"), "双面光照", N_(
        "OpenGL lights front faces only unless GL_LIGHT_MODEL_TWO_SIDE is true; then back faces use the back "
        "material and the reversed normal, as inside a cut-open sphere. Note the lecture's slide: it turns two-sided "
        "lighting on with glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE), a typo; the call is "
        "glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE), the property the slide before it names."),
        "two-side",
        (Step(N_("Switch two-sided off in the editors: the inside is lit as if it were the outside."),
              "light_model.two_side"),
         Step(N_("Switch it on and drag the back material's diffuse green."), "objects[0].back_material.diffuse[1]"),
         Step(N_("Drag the clip plane's d: cut the sphere higher or lower."), "state.clip_planes[0][3]")),
        N_("Pick a point inside the bowl: the inspector says \"back face\" and uses the back material."), (0.5, 0.5)),
    Lesson(13, N_("The homework hw5"), "作业 hw5", N_(
        "Draw a table from GLUT solids with a Utah teapot, a sphere and a cube on it, set the lights and materials "
        "and place the camera for a pleasing picture. This is one answer: a warm key light, a cool fill and a spot "
        "from above."),
        "hw5",
        (Step(N_("Drag the key light's diffuse blue down: the scene warms."), "lights[0].diffuse[2]"),
         Step(N_("Drag the spot light's GL_SPOT_CUTOFF: its pool on the table grows (shading per-pixel shows it best)."),
              "lights[2].spot_cutoff"),
         Step(N_("Drag the camera's eye y: look from higher up."), "camera.look_at.eye[1]"),
         Step(N_("Drag GL_LIGHT_MODEL_AMBIENT: the unlit side's darkness."), "light_model.ambient[0]")),
        N_("Pick the teapot: gold from teapots.c, lit by three lights, each its own row in the inspector."),
        (0.45, 0.45)),
    # The figures are tutor.lighting.highlight's for this scene's light (30 degrees from the eye) and
    # exponent (10), and at 90 and 150 degrees (`tutor bench highlight`); tests/test_phong_blinn.py
    # measures them again.
    Lesson(14, N_("Phong and Blinn: the lecture's highlight and GL's"), "观察点的位置设定", N_(
        "The local-viewer slide writes Phong's specular term I_s = I_p K_s (V.R)^n, R the direction to the light "
        "reflected about the normal. OpenGL computes Blinn's (N.H)^shininess instead, H halfway between L and V, "
        "so a highlight worked out by hand from the slide is not the one GL draws. The angle between V and R is "
        "about twice the angle between N and H, so for the same exponent GL's highlight is the wider one (here "
        "Phong's covers 0.27 of its area), and n_Blinn = 4 n_Phong gives about the same highlight. Measured on "
        "this sphere (tutor bench highlight), n = 10: with the light 30 degrees from the eye the best Blinn "
        "exponent is 40 (4.0 n), and 4n leaves at most 0.02 between the two specular factors. With the light 90 "
        "degrees from the eye the best is 29 (2.9 n) and none fits well (the best leaves 0.14, 4n leaves 0.25): "
        "along the plane of L, N and V the ratio is still 4, across it only 4 cos^2(45 degrees) = 2. At 150 "
        "degrees, near grazing, the best is 0.4 n and Phong's highlight is the wider. The specular model is the "
        "tutor's teaching option: GL and the exported C always compute Blinn's."),
        "phong-blinn",
        (Step(N_("Switch the specular model to phong in the editors: with the same exponent, 10, the lecture's "
                 "highlight is smaller."), "state.specular_model"),
         Step(N_("Switch back to blinn and drag GL_SHININESS to 40: GL's highlight now looks like Phong's at 10."),
              "objects[0].material.shininess"),
         Step(N_("Drag the light position's z to 0 (the light 90 degrees from the eye) and switch between the two: "
                 "Phong's highlight stretches across, and no shininess makes Blinn's match it."),
              "lights[0].position[2]")),
        N_("The inspector shows GL's (N.H)^shininess and the lecture's (V.R)^n at the picked point: both 1 at the "
           "highlight's center, apart around it."),
        (0.62, 0.45)),
)


def lesson(number: int) -> Lesson:
    """Lesson ``number`` (1-based); KeyError naming the range if there is none."""
    for item in LESSONS:
        if item.number == number:
            return item
    raise KeyError(f"no lesson {number} (lessons 1..{len(LESSONS)})")
