/* glPushMatrix / glPopMatrix limits of the modelview, projection and texture stacks. */
#include "probe.h"

static void depths(const char *label)
{
   int v[3];
   fill_i(v, 3);
   glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &v[0]);
   glGetIntegerv(GL_PROJECTION_STACK_DEPTH, &v[1]);
   glGetIntegerv(GL_TEXTURE_STACK_DEPTH, &v[2]);
   ints(label, v, 3);
}

static void exercise(GLenum mode, const char *name, int pushes)
{
   char label[96];
   glMatrixMode(mode);
   for (int k = 1; k <= pushes; k++) {
      glPushMatrix();
      snprintf(label, sizeof label, "%s push %d", name, k);
      step(label);
   }
   depths(name);
   for (int k = 1; k <= pushes; k++) {
      glPopMatrix();
      snprintf(label, sizeof label, "%s pop %d", name, k);
      step(label);
   }
   depths(name);
}

int main(void)
{
   probe_init();
   int max[3];
   fill_i(max, 3);
   glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, &max[0]);
   glGetIntegerv(GL_MAX_PROJECTION_STACK_DEPTH, &max[1]);
   glGetIntegerv(GL_MAX_TEXTURE_STACK_DEPTH, &max[2]);
   ints("max depths", max, 3);
   depths("initial depths");
   exercise(GL_MODELVIEW, "modelview", 33);
   exercise(GL_PROJECTION, "projection", 33);
   exercise(GL_TEXTURE, "texture", 11);

   /* A pop restores the pushed matrix exactly, and a failed push leaves the top alone. */
   glMatrixMode(GL_MODELVIEW);
   glLoadIdentity();
   glTranslatef(1, 2, 3);
   glPushMatrix();
   glRotatef(30, 0, 1, 0);
   glPopMatrix();
   {
      float m[16];
      glGetFloatv(GL_MODELVIEW_MATRIX, m);
      floats("after push rotate pop", m, 16);
   }
   return 0;
}
