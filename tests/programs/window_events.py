"""A GLUT program that prints every callback it gets, one JSON line each, to compare what
glemu's desktop windows deliver with what real freeglut delivers (tests/test_window.py).

    python3 window_events.py [--wheel] [--no-repeat] [--menu] [--subwindow] [--two] [--slow]

Input callbacks also print glutGetModifiers(); every line names the current window.
``--wheel`` registers glutMouseWheelFunc, ``--no-repeat`` calls glutIgnoreKeyRepeat(1),
``--menu`` attaches a menu with a submenu to the right button, ``--subwindow`` adds a
subwindow with callbacks of its own, ``--two`` a second top-level window ("glemu window
events 2", at 300, 0), ``--slow`` makes each frame take 0.4 s and redraws from the idle
callback. Typing ``q`` leaves the main loop (the program then prints "end"); ``r`` asks for
glutReshapeWindow(200, 150), ``p`` glutPositionWindow(30, 40), ``f`` glutFullScreen, ``l``
glutLeaveFullScreen, ``h`` glutHideWindow (and a timer shows it again 0.5 s later), ``t``
glutSetWindowTitle("renamed"), ``c`` glutSetCursor(GLUT_CURSOR_CROSSHAIR).
"""

import json
import sys
import time

from OpenGL.GL import GL_COLOR_BUFFER_BIT, glClear, glClearColor, glColor3f, glRectf
from OpenGL.GLUT import *  # noqa: F403

INPUT = {"keyboard", "keyboard_up", "special", "special_up", "mouse", "motion", "passive"}


def log(name, *args):
    args = [a.decode("latin-1") if isinstance(a, bytes) else a for a in args]
    record = {"cb": name, "args": args}
    if name in INPUT or name == "wheel":
        record["mod"] = glutGetModifiers()
    record["win"] = glutGetWindow()
    print(json.dumps(record), flush=True)


SLOW = "--slow" in sys.argv


def display():
    log("display")
    if SLOW:
        time.sleep(0.4)
    glClearColor(0.2, 0.3, 0.4, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 0.8, 0.1)
    glRectf(-0.5, -0.5, 0.5, 0.5)
    glutSwapBuffers()


def keyboard(key, x, y):
    log("keyboard", key, x, y)
    if key == b"q":
        glutLeaveMainLoop()
    elif key == b"r":
        glutReshapeWindow(200, 150)
    elif key == b"p":
        glutPositionWindow(30, 40)
    elif key == b"f":
        glutFullScreen()
    elif key == b"l":
        glutLeaveFullScreen()
    elif key == b"h":
        window = glutGetWindow()
        glutHideWindow()
        glutTimerFunc(500, lambda value: (glutSetWindow(value), glutShowWindow()), window)
    elif key == b"t":
        glutSetWindowTitle(b"renamed")
    elif key == b"c":
        glutSetCursor(GLUT_CURSOR_CROSSHAIR)


def register(prefix=""):
    glutDisplayFunc(display)
    glutReshapeFunc(lambda w, h: log(prefix + "reshape", w, h))
    glutKeyboardFunc(keyboard)
    glutKeyboardUpFunc(lambda k, x, y: log("keyboard_up", k, x, y))
    glutSpecialFunc(lambda k, x, y: log("special", k, x, y))
    glutSpecialUpFunc(lambda k, x, y: log("special_up", k, x, y))
    glutMouseFunc(lambda b, s, x, y: log("mouse", b, s, x, y))
    glutMotionFunc(lambda x, y: log("motion", x, y))
    glutPassiveMotionFunc(lambda x, y: log("passive", x, y))
    glutEntryFunc(lambda state: log("entry", state))
    glutWindowStatusFunc(lambda state: log("status", state))
    glutCloseFunc(lambda: log("close"))


def main():
    options = set(sys.argv[1:])
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE)
    glutInitWindowSize(240, 180)
    glutInitWindowPosition(0, 0)
    glutCreateWindow(b"glemu window events")
    glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS)
    register()
    if "--wheel" in options:
        glutMouseWheelFunc(lambda wheel, direction, x, y: log("wheel", wheel, direction, x, y))
    if "--no-repeat" in options:
        glutIgnoreKeyRepeat(1)
    if "--menu" in options:
        glutMenuStatusFunc(lambda status, x, y: log("menu_status", status, x, y))
        sub = glutCreateMenu(lambda value: log("menu", value, glutGetMenu()))
        glutAddMenuEntry(b"three", 3)
        top = glutCreateMenu(lambda value: log("menu", value, glutGetMenu()))
        glutAddMenuEntry(b"one", 1)
        glutAddMenuEntry(b"two", 2)
        glutAddSubMenu(b"more", sub)
        glutAttachMenu(GLUT_RIGHT_BUTTON)
        log("menus", top, sub)
    if "--subwindow" in options:
        glutCreateSubWindow(1, 120, 90, 100, 80)
        register("sub_")
    if "--two" in options:
        glutInitWindowPosition(300, 0)
        glutCreateWindow(b"glemu window events 2")
        register("two_")
    if SLOW:
        glutIdleFunc(glutPostRedisplay)
    glutMainLoop()
    print(json.dumps({"cb": "end"}), flush=True)


main()
