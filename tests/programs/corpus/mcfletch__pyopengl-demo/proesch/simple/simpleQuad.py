#! /usr/bin/env python
# Copyright (C) 2007  "Peter Roesch" <Peter.Roesch@fh-augsburg.de>
#
# This code is licensed under the PyOpenGL License.
# Details are given in the file license.txt included in this distribution.

from __future__ import absolute_import
from __future__ import print_function
import sys
try:
  from OpenGL.GLUT import *
  from OpenGL.GL import *
  from OpenGL.GLU import *
except:
  print(''' Error PyOpenGL not installed properly !!''')
  sys.exit(  )

def display(  ):
	"""OpenGL display method."""
	glClear( GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT )
	glColor3f( 1, 1, 1 )
	glBegin( GL_QUADS )
	glVertex3f( -0.5, 0.5, 0 )
	glVertex3f( -0.5, -0.5, 0 )
	glVertex3f( 0.5, -0.5, 0 )
	glVertex3f( 0.5, 0.5, 0 )
	glEnd(  )
	glFlush (  )

def init(  ):
	"""OpenGL/glut init method."""
	glClearColor ( 0, 0, 0, 0 )
	glShadeModel( GL_SMOOTH )

glutInit( sys.argv )
glutInitDisplayMode( GLUT_SINGLE | GLUT_RGB )
glutInitWindowSize( 250, 250 )
glutInitWindowPosition( 100, 100 )
glutCreateWindow( sys.argv[0] )
init(  )
glutDisplayFunc( display )
glutMainLoop(  )
