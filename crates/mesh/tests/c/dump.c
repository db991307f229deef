/* Dumps what freeglut 3.4's glutSolid* functions hand to OpenGL.
 *
 * This program defines the few GL 1.1 vertex-array entry points freeglut's
 * solid shapes use (glVertexPointer, glNormalPointer, glTexCoordPointer,
 * glDrawElements, glDrawArrays, glEnable/DisableClientState). Linked with
 * -rdynamic, these definitions interpose on libGL's, so every draw call is
 * written to stdout instead of being rendered: the resolved vertex sequence
 * with its index, position and normal. A real window is still needed because
 * glutInit/glutCreateWindow must succeed: run it under xvfb-run.
 *
 * Build: cc dump.c -rdynamic -lglut -lGL -lm -o dump
 * Run:   xvfb-run -a ./dump > freeglut.txt
 *
 * Output lines:
 *   SHAPE <name>
 *   DRAW <mode: 4 = GL_TRIANGLES, 5 = GL_TRIANGLE_STRIP> <count>
 *   V <index> px py pz nx ny nz      (count lines, %.9g so f32 round-trips)
 */
#include <GL/freeglut.h>
#include <stdio.h>

static const GLfloat *vertex_ptr;
static const GLfloat *normal_ptr;

void glEnableClientState(GLenum a) { (void)a; }
void glDisableClientState(GLenum a) { (void)a; }
void glVertexPointer(GLint size, GLenum type, GLsizei stride, const void *p)
{
    (void)size; (void)type; (void)stride;
    vertex_ptr = p;
}
void glNormalPointer(GLenum type, GLsizei stride, const void *p)
{
    (void)type; (void)stride;
    normal_ptr = p;
}
void glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const void *p)
{
    (void)size; (void)type; (void)stride; (void)p;
}

static void emit(unsigned idx)
{
    const GLfloat *v = vertex_ptr + 3 * idx, *n = normal_ptr + 3 * idx;
    printf("V %u %.9g %.9g %.9g %.9g %.9g %.9g\n", idx, v[0], v[1], v[2], n[0], n[1], n[2]);
}

void glDrawElements(GLenum mode, GLsizei count, GLenum type, const void *indices)
{
    GLsizei i;
    printf("DRAW %u %d\n", mode, count);
    for (i = 0; i < count; i++) {
        unsigned idx = type == GL_UNSIGNED_SHORT ? ((const GLushort *)indices)[i]
                                                 : ((const GLuint *)indices)[i];
        emit(idx);
    }
}

void glDrawArrays(GLenum mode, GLint first, GLsizei count)
{
    GLsizei i;
    printf("DRAW %u %d\n", mode, count);
    for (i = 0; i < count; i++)
        emit((unsigned)(first + i));
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(16, 16);
    glutCreateWindow("dump");

    printf("SHAPE teapot 1\n");              glutSolidTeapot(1.0);
    printf("SHAPE teapot 0.7\n");            glutSolidTeapot(0.7);
    printf("SHAPE sphere 1 16 16\n");        glutSolidSphere(1.0, 16, 16);
    printf("SHAPE sphere 0.5 7 3\n");        glutSolidSphere(0.5, 7, 3);
    printf("SHAPE torus 0.275 0.85 10 15\n"); glutSolidTorus(0.275, 0.85, 10, 15);
    printf("SHAPE torus 0.25 0.75 28 28\n"); glutSolidTorus(0.25, 0.75, 28, 28);
    printf("SHAPE cone 1 2 12 4\n");         glutSolidCone(1.0, 2.0, 12, 4);
    printf("SHAPE cone 0.5 1.5 5 1\n");      glutSolidCone(0.5, 1.5, 5, 1);
    printf("SHAPE cube 1\n");                glutSolidCube(1.0);
    printf("SHAPE cube 2.5\n");              glutSolidCube(2.5);
    printf("SHAPE cylinder 1 2 12 4\n");     glutSolidCylinder(1.0, 2.0, 12, 4);
    printf("SHAPE cylinder 0.5 1.5 5 1\n");  glutSolidCylinder(0.5, 1.5, 5, 1);
    printf("SHAPE icosahedron\n");           glutSolidIcosahedron();
    printf("END\n");
    return 0;
}
