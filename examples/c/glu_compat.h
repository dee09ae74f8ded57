/* <GL/glu.h> when the GLU development package is installed; otherwise declarations of the GLU
 * 1.3 functions these examples call (the runtime libGLU.so.1 is all they need). */
#ifndef FIXEDGL_GLU_COMPAT_H
#define FIXEDGL_GLU_COMPAT_H
#include <GL/gl.h>
#if defined(__has_include) && !defined(FIXEDGL_FORCE_GLU_DECLS)
#if __has_include(<GL/glu.h>)
#include <GL/glu.h>
#define FIXEDGL_HAVE_GLU_H 1
#endif
#endif
#ifndef FIXEDGL_HAVE_GLU_H
#ifdef __cplusplus
extern "C" {
#endif
typedef struct GLUquadric GLUquadric;
#define GLU_SMOOTH 100000
GLUquadric *gluNewQuadric(void);
void gluDeleteQuadric(GLUquadric *q);
void gluQuadricNormals(GLUquadric *q, GLenum normal);
void gluSphere(GLUquadric *q, GLdouble radius, GLint slices, GLint stacks);
void gluCylinder(GLUquadric *q, GLdouble base, GLdouble top, GLdouble height, GLint slices, GLint stacks);
void gluDisk(GLUquadric *q, GLdouble inner, GLdouble outer, GLint slices, GLint loops);
void gluPerspective(GLdouble fovy, GLdouble aspect, GLdouble zNear, GLdouble zFar);
void gluLookAt(GLdouble eyeX, GLdouble eyeY, GLdouble eyeZ, GLdouble centerX, GLdouble centerY, GLdouble centerZ,
               GLdouble upX, GLdouble upY, GLdouble upZ);
#ifdef __cplusplus
}
#endif
#endif
#endif
