"""A GLUT program that draws one frame and then never ends another, stuck where argv[1]
says: in its idle callback (`idle`), in display (`display`), in time.sleep (`sleep`), in
input() (`input`), or in time.sleep catching every exception, glemu's stop too (`swallow`).
"""

import sys
import time

from OpenGL.GL import *
from OpenGL.GLUT import *

HOW = sys.argv[1]
frames = 0


def display():
    global frames
    frames += 1
    if frames > 1 and HOW == "display":
        while True:
            pass
    glClearColor(0.2, 0.4, 0.6, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glutSwapBuffers()


def idle():
    if HOW == "idle":
        while True:
            pass
    elif HOW == "sleep":
        time.sleep(3600)
    elif HOW == "input":
        input()
    elif HOW == "swallow":
        while True:
            try:
                time.sleep(3600)
            except BaseException:
                pass
    glutPostRedisplay()


glutInit()
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(16, 12)
glutCreateWindow(b"stuck")
glutDisplayFunc(display)
glutIdleFunc(idle)
glutMainLoop()
