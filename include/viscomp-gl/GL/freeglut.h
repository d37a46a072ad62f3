/*
 * GL/freeglut.h: GLUT 3.7 (GL/glut.h) and the freeglut extensions (GL/freeglut_ext.h) that
 * viscomp implements.
 */
#ifndef VISCOMP_FREEGLUT_H
#define VISCOMP_FREEGLUT_H

#include <GL/glut.h>
#include <GL/freeglut_ext.h>

#endif /* VISCOMP_FREEGLUT_H */
