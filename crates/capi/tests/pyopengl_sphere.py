"""A lit sphere through PyOpenGL's OSMesa platform (a client fixedgl did not write).
Run: PYOPENGL_PLATFORM=osmesa /usr/bin/python3 pyopengl_sphere.py out.pam
Writes the image (top row first) and prints GL_VENDOR."""
import sys

from OpenGL import GL, GLU, arrays
from OpenGL.osmesa import OSMesaCreateContextExt, OSMesaMakeCurrent, OSMesaDestroyContext, OSMESA_RGBA

W, H = 160, 120
ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, None)
buf = arrays.GLubyteArray.zeros((H, W, 4))
if not OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, W, H):
    sys.exit("OSMesaMakeCurrent failed")

GL.glMatrixMode(GL.GL_PROJECTION)
GL.glLoadIdentity()
GLU.gluPerspective(45.0, W / H, 0.5, 10.0)
GL.glMatrixMode(GL.GL_MODELVIEW)
GL.glLoadIdentity()
GL.glTranslatef(0.0, 0.0, -3.0)
GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
GL.glMaterialfv(GL.GL_FRONT, GL.GL_AMBIENT_AND_DIFFUSE, (0.8, 0.3, 0.2, 1.0))
GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (0.9, 0.9, 0.9, 1.0))
GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 25.0)
GL.glEnable(GL.GL_LIGHTING)
GL.glEnable(GL.GL_LIGHT0)
GL.glEnable(GL.GL_DEPTH_TEST)
GL.glClearColor(0.1, 0.1, 0.2, 1.0)
GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
q = GLU.gluNewQuadric()
GLU.gluSphere(q, 1.0, 40, 30)
GLU.gluDeleteQuadric(q)
GL.glFinish()
err = GL.glGetError()
if err:
    sys.exit("GL error 0x%x" % err)

rows = bytes(buf)  # the OSMesa buffer, bottom row first
with open(sys.argv[1], "wb") as f:
    f.write(b"P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n" % (W, H))
    for y in range(H - 1, -1, -1):
        f.write(rows[y * W * 4:(y + 1) * W * 4])
print("vendor:", GL.glGetString(GL.GL_VENDOR).decode())
OSMesaDestroyContext(ctx)
