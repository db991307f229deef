/* quirk_proc_address.c — OSMesaGetProcAddress on names that are not GL/OSMesa entry points.
 * Mesa 22.3.6 (found while writing this suite): OSMesaGetProcAddress("glNoSuchFunction") returns NON-NULL
 * (Mesa's dispatch hands out a stub for any "gl*" name); a "xyz" name without the gl prefix is reported too.
 * Kept separate so a deliberate difference (returning NULL) can be listed in expected-differences.txt.
 * quirk_proc_address.txt only; a 16x16 RGBA context is current. */
#include "../common.h"

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 16, 16);
    report_open("quirk_proc_address");
    report("glLightfv != NULL", "%d", OSMesaGetProcAddress("glLightfv") != NULL);
    report("glNoSuchFunction != NULL", "%d", OSMesaGetProcAddress("glNoSuchFunction") != NULL);
    report("xyzNoSuchFunction != NULL", "%d", OSMesaGetProcAddress("xyzNoSuchFunction") != NULL);
    report("OSMesaNoSuchFunction != NULL", "%d", OSMesaGetProcAddress("OSMesaNoSuchFunction") != NULL);
    report("OSMesaCreateContextExt != NULL", "%d", OSMesaGetProcAddress("OSMesaCreateContextExt") != NULL);
    report_errors_drain("errors at end");
    report_close();
    return 0;
}
