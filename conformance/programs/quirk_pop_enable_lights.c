/* quirk_pop_enable_lights.c — glPopAttrib(GL_ENABLE_BIT) and the GL_LIGHTi enables.
 * §6.1.14 / Table 6.x: ENABLE_BIT saves every enable flag, GL_LIGHT0..7 included, so a light enabled after
 * glPushAttrib(GL_ENABLE_BIT) is disabled again by glPopAttrib. Mesa 22.3.6 llvmpipe leaves it enabled
 * (found by push_attrib.c while writing this suite). glimmer follows the spec (pinned by
 * crates/glimmer/tests/errors_and_state.rs::pop_enable_bit_restores_light_enables); this program is listed
 * in expected-differences.txt. Also checks the light enable that WAS on at push time stays on.
 * quirk_pop_enable_lights.txt only; a 16x16 RGBA context is current. */
#include "../common.h"

static void rep(const char *key, GLenum cap)
{
    report(key, "%s", glIsEnabled(cap) ? "TRUE" : "FALSE");
}

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 16, 16);
    report_open("quirk_pop_enable_lights");
    glEnable(GL_LIGHT2);
    glPushAttrib(GL_ENABLE_BIT);
    glEnable(GL_LIGHT5);
    glDisable(GL_LIGHT2);
    glPopAttrib();
    rep("LIGHT5 enabled after push, after pop", GL_LIGHT5);
    rep("LIGHT2 disabled after push, after pop", GL_LIGHT2);
    report_error("errors");
    report_close();
    return 0;
}
