/* errors.c — error codes after deliberate misuse (one glGetError per misuse), values unchanged after errors,
 * Begin/End misuse, matrix/attrib stack overflow and underflow. Output: errors.txt only.
 * 16x16 RGBA context (conf_begin). Each line "what = GL_ERROR_NAME". */
#include "../common.h"

static void stack_probe(const char *name, GLenum mode)
{
    char key[96];
    glMatrixMode(mode);
    int pushes = 0;
    GLenum e = GL_NO_ERROR;
    for (int k = 0; k < 100; k++) {
        glPushMatrix();
        e = glGetError();
        if (e != GL_NO_ERROR) break;
        pushes++;
    }
    snprintf(key, sizeof key, "%s successful pushes before error", name);
    report(key, "%d", pushes);
    snprintf(key, sizeof key, "%s overflow error", name);
    report(key, "%s", conf_error_name(e));
    GLint depth;
    glGetIntegerv(mode == GL_MODELVIEW ? GL_MODELVIEW_STACK_DEPTH :
                  mode == GL_PROJECTION ? GL_PROJECTION_STACK_DEPTH : GL_TEXTURE_STACK_DEPTH, &depth);
    snprintf(key, sizeof key, "%s depth at overflow", name);
    report(key, "%d", depth);
    for (int k = 0; k < pushes; k++) glPopMatrix();
    report_errors_drain("pops back to depth 1");
    glPopMatrix();
    snprintf(key, sizeof key, "%s pop at depth 1", name);
    report_error(key);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 16, 16);
    report_open("errors");
    report_errors_drain("initial");
    GLfloat v4[] = {0.5f, 0.5f, 0.5f, 1}, f[4];

    /* ---- glLight ---- */
    glLightfv(GL_LIGHT0 + 8, GL_AMBIENT, v4); report_error("glLightfv(GL_LIGHT0+8)");
    glLightfv(GL_LIGHT0 - 1, GL_AMBIENT, v4); report_error("glLightfv(GL_LIGHT0-1)");
    glLightf(GL_LIGHT0, 0x1234, 1); report_error("glLightf bad pname");
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, -1); report_error("SPOT_EXPONENT -1");
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 128.5f); report_error("SPOT_EXPONENT 128.5");
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 128); report_error("SPOT_EXPONENT 128");
    glGetLightfv(GL_LIGHT0, GL_SPOT_EXPONENT, f); report_f("SPOT_EXPONENT now", f, 1);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 91); report_error("SPOT_CUTOFF 91");
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 179.9f); report_error("SPOT_CUTOFF 179.9");
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, -0.5f); report_error("SPOT_CUTOFF -0.5");
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.5f); report_error("SPOT_CUTOFF 180.5");
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90); report_error("SPOT_CUTOFF 90");
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 0); report_error("SPOT_CUTOFF 0");
    glGetLightfv(GL_LIGHT0, GL_SPOT_CUTOFF, f); report_f("SPOT_CUTOFF now", f, 1);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180); report_error("SPOT_CUTOFF 180");
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, -0.1f); report_error("CONSTANT_ATTENUATION -0.1");
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, -1); report_error("LINEAR_ATTENUATION -1");
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, -1); report_error("QUADRATIC_ATTENUATION -1");
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0); report_error("CONSTANT_ATTENUATION 0");
    glGetLightfv(GL_LIGHT0, GL_CONSTANT_ATTENUATION, f); report_f("CONSTANT_ATTENUATION now", f, 1);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1);
    glLightf(GL_LIGHT0, GL_POSITION, 2.0f); report_error("glLightf(GL_LIGHT0, GL_POSITION, 2)");
    glGetLightfv(GL_LIGHT0, GL_POSITION, f); report_f("POSITION after glLightf(POSITION)", f, 4);
    glLightf(GL_LIGHT0, GL_AMBIENT, 0.5f); report_error("glLightf(GL_LIGHT0, GL_AMBIENT, 0.5)");
    glGetLightfv(GL_LIGHT0, GL_AMBIENT, f); report_f("AMBIENT after glLightf(AMBIENT)", f, 4);
    glLighti(GL_LIGHT0, GL_SPOT_DIRECTION, 1); report_error("glLighti(GL_LIGHT0, GL_SPOT_DIRECTION, 1)");
    glGetLightfv(GL_LIGHT1, 0x1234, f); report_error("glGetLightfv bad pname");
    glGetLightfv(GL_LIGHT0 + 8, GL_AMBIENT, f); report_error("glGetLightfv(GL_LIGHT0+8)");

    /* ---- glMaterial ---- */
    glMaterialf(GL_FRONT, GL_SHININESS, 128.5f); report_error("SHININESS 128.5");
    glMaterialf(GL_FRONT, GL_SHININESS, -1); report_error("SHININESS -1");
    glMaterialf(GL_FRONT, GL_SHININESS, 128); report_error("SHININESS 128");
    glGetMaterialfv(GL_FRONT, GL_SHININESS, f); report_f("FRONT SHININESS now", f, 1);
    glMaterialf(GL_FRONT, GL_AMBIENT, 0.5f); report_error("glMaterialf(GL_FRONT, GL_AMBIENT, 0.5)");
    glMaterialfv(0x1234, GL_AMBIENT, v4); report_error("glMaterialfv bad face");
    glMaterialfv(GL_FRONT, 0x1234, v4); report_error("glMaterialfv bad pname");
    glMaterialfv(GL_FRONT, GL_POSITION, v4); report_error("glMaterialfv(GL_POSITION)");
    glGetMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, f); report_error("glGetMaterialfv(GL_FRONT_AND_BACK)");
    glGetMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, f); report_error("glGetMaterialfv(AMBIENT_AND_DIFFUSE)");

    /* ---- light model, colour material, shade model ---- */
    glLightModelf(0x1234, 1); report_error("glLightModelf bad pname");
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, 0x1234); report_error("COLOR_CONTROL bad value");
    glLightModelf(GL_LIGHT_MODEL_AMBIENT, 0.5f); report_error("glLightModelf(LIGHT_MODEL_AMBIENT)");
    glColorMaterial(0x1234, GL_DIFFUSE); report_error("glColorMaterial bad face");
    glColorMaterial(GL_FRONT, GL_SHININESS); report_error("glColorMaterial(GL_SHININESS)");
    glShadeModel(0x1234); report_error("glShadeModel bad");
    glShadeModel(GL_FLAT); report_error("glShadeModel(GL_FLAT)");
    glShadeModel(GL_SMOOTH);

    /* ---- Begin/End misuse ---- */
    glBegin(0x1234); report_error("glBegin bad mode");
    glEnd(); report_error("glEnd without glBegin");
    glBegin(GL_TRIANGLES); glBegin(GL_TRIANGLES); glEnd(); report_error("glBegin inside glBegin");
    glBegin(GL_POINTS); glLightfv(GL_LIGHT0, GL_AMBIENT, v4); glEnd(); report_error("glLightfv inside Begin/End");
    glBegin(GL_POINTS); glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 1); glEnd(); report_error("glLightModelf inside Begin/End");
    glBegin(GL_POINTS); glColorMaterial(GL_FRONT, GL_DIFFUSE); glEnd(); report_error("glColorMaterial inside Begin/End");
    glBegin(GL_POINTS); glShadeModel(GL_FLAT); glEnd(); report_error("glShadeModel inside Begin/End");
    glBegin(GL_POINTS); glMaterialfv(GL_FRONT, GL_DIFFUSE, v4); glNormal3f(0, 0, 1); glColor3f(1, 0, 0); glEnd();
    report_error("glMaterialfv/glNormal/glColor inside Begin/End");
    glBegin(GL_POINTS); glEnable(GL_LIGHTING); glEnd(); report_error("glEnable inside Begin/End");
    report("LIGHTING enabled after glEnable inside Begin/End", "%d", glIsEnabled(GL_LIGHTING));
    glBegin(GL_POINTS); glLoadIdentity(); glEnd(); report_error("glLoadIdentity inside Begin/End");
    glBegin(GL_POINTS); glPushMatrix(); glEnd(); report_error("glPushMatrix inside Begin/End");
    glBegin(GL_POINTS); glViewport(0, 0, 1, 1); glEnd(); report_error("glViewport inside Begin/End");
    glBegin(GL_POINTS); glGetFloatv(GL_CURRENT_COLOR, f); glEnd(); report_error("glGetFloatv inside Begin/End");
    glBegin(GL_POINTS); {
        GLenum inner = glGetError();
        glEnd();
        report("glGetError inside Begin/End returns", "%s", conf_error_name(inner));
        report_error("error after glEnd following glGetError inside");
    }
    glBegin(GL_POINTS); glFinish(); glEnd(); report_error("glFinish inside Begin/End");
    glBegin(GL_POINTS); glNewList(1, GL_COMPILE); glEnd(); report_error("glNewList inside Begin/End");
    glEndList(); report_errors_drain("cleanup");

    /* ---- enables, enums, values ---- */
    glEnable(0x1234); report_error("glEnable bad");
    glIsEnabled(0x1234); report_error("glIsEnabled bad");
    glDisable(GL_LIGHT0 + 8); report_error("glDisable(GL_LIGHT0+8)");
    glMatrixMode(0x1234); report_error("glMatrixMode bad");
    glGetFloatv(0x1234, f); report_error("glGetFloatv bad pname");
    glDepthFunc(0x1234); report_error("glDepthFunc bad");
    glBlendFunc(0x1234, GL_ONE); report_error("glBlendFunc bad src");
    glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE); report_error("glBlendFunc dst SRC_ALPHA_SATURATE");
    glBlendFunc(GL_ONE, GL_ZERO);
    glCullFace(0x1234); report_error("glCullFace bad");
    glFrontFace(0x1234); report_error("glFrontFace bad");
    glPolygonMode(GL_FRONT, 0x1234); report_error("glPolygonMode bad mode");
    glPolygonMode(0x1234, GL_LINE); report_error("glPolygonMode bad face");
    glPointSize(0); report_error("glPointSize(0)");
    glPointSize(-1); report_error("glPointSize(-1)");
    glLineWidth(0); report_error("glLineWidth(0)");
    glViewport(0, 0, -1, 4); report_error("glViewport negative width");
    glDrawArrays(GL_TRIANGLES, 0, -1); report_error("glDrawArrays negative count");
    glReadPixels(0, 0, 1, 1, 0x1234, GL_UNSIGNED_BYTE, f); report_error("glReadPixels bad format");
    glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, f); report_error("glReadPixels negative width");
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glPopAttrib();
    report_error("push/pop attrib all bits");

    /* ---- only the first error is kept until glGetError ---- */
    glEnable(0x1234);
    glPointSize(-1);
    report_errors_drain("INVALID_ENUM then INVALID_VALUE, drained");

    /* ---- stacks ---- */
    stack_probe("MODELVIEW", GL_MODELVIEW);
    stack_probe("PROJECTION", GL_PROJECTION);
    stack_probe("TEXTURE", GL_TEXTURE);
    {
        int pushes = 0;
        GLenum e = GL_NO_ERROR;
        for (int k = 0; k < 100; k++) {
            glPushAttrib(GL_LIGHTING_BIT);
            e = glGetError();
            if (e != GL_NO_ERROR) break;
            pushes++;
        }
        report("attrib successful pushes before error", "%d", pushes);
        report("attrib overflow error", "%s", conf_error_name(e));
        for (int k = 0; k < pushes; k++) glPopAttrib();
        report_errors_drain("attrib pops");
        glPopAttrib(); report_error("glPopAttrib at depth 0");
        glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
        glPopClientAttrib();
        glPopClientAttrib(); report_error("glPopClientAttrib at depth 0");
    }
    report_errors_drain("final");
    report_close();
    return 0;
}
