/* The Red Book teapots.c state sequence on Mesa's OSMesa, drawing the teapot mesh the test
 * hands over (glimmer_mesh::teapot(1.0), which is freeglut's glutSolidTeapot vertex for vertex)
 * with client vertex arrays. Usage: teapots_osmesa DATA OUT.rgba WIDTH HEIGHT.
 * DATA: "nv ni", nv lines "x y z nx ny nz", ni indices, "nm", nm lines
 * "x y  ar ag ab  dr dg db  sr sg sb  shininess". OUT: RGBA8 rows, top row first. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>

int main(int argc, char **argv) {
    if (argc != 5) return 2;
    FILE *f = fopen(argv[1], "r");
    if (!f) return 3;
    int nv, ni, nm;
    if (fscanf(f, "%d %d", &nv, &ni) != 2) return 4;
    GLfloat *pos = malloc(sizeof(GLfloat) * 3 * nv), *nor = malloc(sizeof(GLfloat) * 3 * nv);
    GLuint *idx = malloc(sizeof(GLuint) * ni);
    for (int i = 0; i < nv; i++)
        if (fscanf(f, "%f %f %f %f %f %f", &pos[3 * i], &pos[3 * i + 1], &pos[3 * i + 2], &nor[3 * i],
                   &nor[3 * i + 1], &nor[3 * i + 2]) != 6) return 5;
    for (int i = 0; i < ni; i++)
        if (fscanf(f, "%u", &idx[i]) != 1) return 6;
    if (fscanf(f, "%d", &nm) != 1) return 7;
    GLfloat (*mat)[12] = malloc(sizeof(GLfloat) * 12 * nm);
    for (int i = 0; i < nm; i++)
        for (int k = 0; k < 12; k++)
            if (fscanf(f, "%f", &mat[i][k]) != 1) return 8;
    fclose(f);

    int w = atoi(argv[3]), h = atoi(argv[4]);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char *buf = malloc((size_t)w * h * 4);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) return 9;
    glDisable(GL_DITHER);

    /* teapots.c init() */
    GLfloat ambient[] = {0.0, 0.0, 0.0, 1.0};
    GLfloat diffuse[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat position[] = {0.0, 3.0, 3.0, 0.0};
    GLfloat lmodel_ambient[] = {0.2, 0.2, 0.2, 1.0};
    GLfloat local_view[] = {0.0};
    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lmodel_ambient);
    glLightModelfv(GL_LIGHT_MODEL_LOCAL_VIEWER, local_view);
    glFrontFace(GL_CW);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_NORMALIZE);
    glEnable(GL_DEPTH_TEST);

    /* teapots.c reshape() */
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(0.0, 16.0, 0.0, 16.0 * (GLfloat)h / (GLfloat)w, -10.0, 10.0);
    else
        glOrtho(0.0, 16.0 * (GLfloat)w / (GLfloat)h, 0.0, 16.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);

    /* display(); glimmer's gallery clears to opaque black */
    glClearColor(0.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glNormalPointer(GL_FLOAT, 0, nor);
    for (int i = 0; i < nm; i++) {
        GLfloat m[4];
        glPushMatrix();
        glTranslatef(mat[i][0], mat[i][1], 0.0);
        m[3] = 1.0;
        m[0] = mat[i][2]; m[1] = mat[i][3]; m[2] = mat[i][4];
        glMaterialfv(GL_FRONT, GL_AMBIENT, m);
        m[0] = mat[i][5]; m[1] = mat[i][6]; m[2] = mat[i][7];
        glMaterialfv(GL_FRONT, GL_DIFFUSE, m);
        m[0] = mat[i][8]; m[1] = mat[i][9]; m[2] = mat[i][10];
        glMaterialfv(GL_FRONT, GL_SPECULAR, m);
        glMaterialf(GL_FRONT, GL_SHININESS, mat[i][11]);
        glDrawElements(GL_TRIANGLES, ni, GL_UNSIGNED_INT, idx);
        glPopMatrix();
    }
    glFinish();
    FILE *out = fopen(argv[2], "wb");
    if (!out) return 10;
    for (int y = h - 1; y >= 0; y--) fwrite(buf + (size_t)y * w * 4, 1, (size_t)w * 4, out);
    fclose(out);
    OSMesaDestroyContext(ctx);
    return 0;
}
