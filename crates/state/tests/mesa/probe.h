/* Shared helpers of the OSMesa probes run by crates/state/tests/mesa_probes.rs.
 *
 * Each probe makes a tiny OSMesa context and prints one line per step:
 *   <label> err=0x<glGetError after the call> [f <float bits as 8 hex digits>...] [i <ints>...]
 * The Rust test replays the same steps through glimmer-state and prints the same lines.
 * Outputs whose values are read back are pre-filled with a sentinel, so a call that fails
 * must leave the sentinel in place on both sides. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SENTINEL_F 12345.0f
#define SENTINEL_I (-12345)

static unsigned char probe_color_buffer[8 * 8 * 4];

static void probe_init(void)
{
   OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
   if (!ctx) {
      fprintf(stderr, "FATAL: OSMesaCreateContextExt failed\n");
      exit(2);
   }
   if (!OSMesaMakeCurrent(ctx, probe_color_buffer, GL_UNSIGNED_BYTE, 8, 8)) {
      fprintf(stderr, "FATAL: OSMesaMakeCurrent failed\n");
      exit(2);
   }
   while (glGetError() != GL_NO_ERROR) {}
}

static uint32_t probe_bits(float f)
{
   uint32_t u;
   memcpy(&u, &f, sizeof u);
   return u;
}

/* A set call: just its error. */
static void step(const char *label)
{
   printf("%s err=0x%04x\n", label, glGetError());
}

static void fill_f(float *v, int n) { for (int k = 0; k < n; k++) v[k] = SENTINEL_F; }
static void fill_i(int *v, int n) { for (int k = 0; k < n; k++) v[k] = SENTINEL_I; }

/* A get call: its error, then n floats (as bit patterns). */
static void floats(const char *label, const float *v, int n)
{
   printf("%s err=0x%04x f", label, glGetError());
   for (int k = 0; k < n; k++) printf(" %08x", probe_bits(v[k]));
   printf("\n");
}

static void ints(const char *label, const int *v, int n)
{
   printf("%s err=0x%04x i", label, glGetError());
   for (int k = 0; k < n; k++) printf(" %d", v[k]);
   printf("\n");
}
