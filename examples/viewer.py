"""A teapot to turn with the mouse, in a window: `glemu run --window examples/viewer.py`.

Drag with the left button to turn it, with the middle button (or turn the wheel) to move
closer or away; the right button opens a menu of shading, material and wireframe. Keys:
s toggles smooth and flat shading, w the wireframe, the arrow keys turn it by steps,
r puts it back, q or Esc quits.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

MATERIALS = {
    "gold": ((0.25, 0.2, 0.07, 1.0), (0.75, 0.61, 0.23, 1.0), (0.63, 0.56, 0.37, 1.0), 51.2),
    "jade": ((0.14, 0.22, 0.16, 1.0), (0.54, 0.89, 0.63, 1.0), (0.32, 0.32, 0.32, 1.0), 12.8),
    "ruby": ((0.17, 0.01, 0.01, 1.0), (0.61, 0.04, 0.04, 1.0), (0.73, 0.63, 0.63, 1.0), 76.8),
}
SMOOTH, FLAT, WIRE, RESET = 1, 2, 3, 4
state = {"spin": [20.0, -30.0], "distance": 4.0, "smooth": True, "wire": False,
         "material": "gold", "drag": None}  # fmt: skip


def init():
    glClearColor(0.08, 0.09, 0.12, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_NORMALIZE)
    glLightfv(GL_LIGHT0, GL_POSITION, (2.0, 3.0, 4.0, 0.0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.3, 0.3, 0.3, 1.0))


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glShadeModel(GL_SMOOTH if state["smooth"] else GL_FLAT)
    ambient, diffuse, specular, shininess = MATERIALS[state["material"]]
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse)
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular)
    glMaterialf(GL_FRONT, GL_SHININESS, shininess)
    glLoadIdentity()
    gluLookAt(0.0, 0.0, state["distance"], 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glRotatef(state["spin"][0], 1.0, 0.0, 0.0)
    glRotatef(state["spin"][1], 0.0, 1.0, 0.0)
    if state["wire"]:
        glutWireTeapot(1.0)
    else:
        glutSolidTeapot(1.0)
    glutSwapBuffers()


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, width / max(height, 1), 0.5, 50.0)
    glMatrixMode(GL_MODELVIEW)


def mouse(button, button_state, x, y):
    if button_state == GLUT_DOWN and button in (GLUT_LEFT_BUTTON, GLUT_MIDDLE_BUTTON):
        state["drag"] = (button, x, y)
    elif button_state == GLUT_UP:
        state["drag"] = None
    if button_state == GLUT_DOWN and button in (3, 4):  # the wheel, as freeglut reports it
        zoom(0.9 if button == 3 else 1.1)


def motion(x, y):
    if state["drag"] is None:
        return
    button, x0, y0 = state["drag"]
    state["drag"] = (button, x, y)
    if button == GLUT_LEFT_BUTTON:
        state["spin"][0] += (y - y0) * 0.5
        state["spin"][1] += (x - x0) * 0.5
        glutPostRedisplay()
    else:
        zoom(1.0 + (y - y0) * 0.01)


def zoom(factor):
    state["distance"] = min(20.0, max(2.0, state["distance"] * factor))
    glutPostRedisplay()


def keyboard(key, x, y):
    if key in (b"q", b"\x1b"):
        sys.exit(0)
    elif key == b"s":
        state["smooth"] = not state["smooth"]
    elif key == b"w":
        state["wire"] = not state["wire"]
    elif key == b"r":
        choose(RESET)
    glutPostRedisplay()


def special(key, x, y):
    steps = {GLUT_KEY_LEFT: (0, -10), GLUT_KEY_RIGHT: (0, 10), GLUT_KEY_UP: (-10, 0),
             GLUT_KEY_DOWN: (10, 0)}  # fmt: skip
    if key in steps:
        state["spin"][0] += steps[key][0]
        state["spin"][1] += steps[key][1]
        glutPostRedisplay()


def choose(value):
    if value == SMOOTH:
        state["smooth"] = True
    elif value == FLAT:
        state["smooth"] = False
    elif value == WIRE:
        state["wire"] = not state["wire"]
    elif value == RESET:
        state.update(spin=[20.0, -30.0], distance=4.0)
    glutPostRedisplay()


def choose_material(value):
    state["material"] = sorted(MATERIALS)[value]
    glutPostRedisplay()


def menus():
    materials = glutCreateMenu(choose_material)
    for number, name in enumerate(sorted(MATERIALS)):
        glutAddMenuEntry(name.encode(), number)
    glutCreateMenu(choose)
    glutAddMenuEntry(b"Smooth shading", SMOOTH)
    glutAddMenuEntry(b"Flat shading", FLAT)
    glutAddMenuEntry(b"Wireframe", WIRE)
    glutAddSubMenu(b"Material", materials)
    glutAddMenuEntry(b"Reset view", RESET)
    glutAttachMenu(GLUT_RIGHT_BUTTON)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(480, 360)
glutCreateWindow(b"glemu viewer")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMouseFunc(mouse)
glutMotionFunc(motion)
glutKeyboardFunc(keyboard)
glutSpecialFunc(special)
menus()
glutMainLoop()
