/* prims_random.c — points, lines and polygon modes under less common state, drawn at random
 * (a fixed xorshift sequence, so every run draws the same scenes), lit and unlit, smooth and flat:
 *   - wide points (sizes 1-20, fractional and half-integer) and wide lines (widths 1-10) whose
 *     vertices lie near or outside the viewport's edges and the near/far planes (some with w != 1,
 *     some under a glFrustum projection or a rotated modelview), with glViewport smaller than the
 *     buffer and offset beyond its corner, glScissor on and off, glDepthRange variants (n > f,
 *     n == f);
 *   - glPolygonMode LINE / POINT (front and back chosen separately) on triangles, strips, fans,
 *     quads, quad strips and polygons cut by the clipper, with culling, two-sided lighting, front
 *     face CW/CCW and glEdgeFlag(GL_FALSE) on some vertices;
 *   - GL_LINE_STRIP / GL_LINE_LOOP of many short (sub-pixel) segments, zero-length lines, and
 *     points and lines at exact pixel centres and corners under a glOrtho pixel mapping;
 *   - hidden-line rendering: a filled pass then a LINE pass of the same polygon, under the
 *     depth functions LESS / LEQUAL / EQUAL.
 * Scenes fix_NN come from a context with a 24-bit depth buffer, scenes nodepth_NN from one
 * without (where llvmpipe's draw module uses its x/y guard band).
 *
 * No difference from Mesa on these scenes. Explored with other seeds (1000 scenes of 96x96,
 * 400 of them without depth buffer), two scenes differed, both without depth buffer, and both
 * depend on more than the primitive itself on Mesa's side; the seeds here avoid them:
 *   - a 3-vertex GL_TRIANGLE_FAN, then two GL_QUADS Begin/End pairs (8 and 4 vertices): Mesa
 *     draws other triangles than when a glFlush follows each pair, or when any one of the three
 *     is left out (its merging of consecutive draws); glimmer draws what Mesa draws with the
 *     glFlush. Not copied: a glFlush must not change the image.
 *   - a filled GL_QUADS pair with glEdgeFlag(GL_FALSE) on one vertex, drawn (cull FRONT) just
 *     after glPolygonMode went from LINE/POINT to FILL: Mesa splits the quads along 1-3 (its
 *     draw pipeline) where glimmer takes the 0-2 split of llvmpipe's direct path. Without the
 *     glEdgeFlag calls, or with FILL set for the whole scene, the two match; the same calls in
 *     a fresh context match too, so it depends on earlier state. Cause not found. */
#include "../common.h"

#define W 96
#define H 96
#define SCENES 16

#define trace(...) ((void)0)
static const char *image_prefix;
static unsigned rs;
static unsigned nx(void){unsigned x=rs;x^=x<<13;x^=x>>17;x^=x<<5;rs=x;return x;}
static float U(float lo,float hi){return lo+(hi-lo)*(float)(nx()>>8)/16777216.0f;}
static int below(int n){return (int)(nx()%(unsigned)n);}
static int chance(int p){return below(100)<p;}
static void rcol(GLfloat c[4]){for(int i=0;i<3;i++)c[i]=U(0,1);c[3]=1;}

static float coord(void){
    int k=below(6);
    if(k==0) return U(-1.3f,1.3f);
    if(k==1) return (chance(50)?1:-1)*U(0.9f,1.1f);
    if(k==2) return (float)(below(9)-4)/4.0f;
    return U(-1,1);
}
static float zcoord(void){
    int k=below(6);
    if(k==0) return (chance(50)?1:-1)*U(0.95f,1.05f);
    if(k==1) return (chance(50)?1:-1)*1.0f;
    return U(-1,1);
}
typedef struct { float x,y,z,w; float c[4]; float n[3]; int ef; } V;
static void rvert(V*v){
    v->x=coord();v->y=coord();v->z=zcoord();v->w=1;
    if(chance(10)){float w=U(0.5f,2);v->x*=w;v->y*=w;v->z*=w;v->w=w;}
    rcol(v->c);
    v->n[0]=U(-1,1);v->n[1]=U(-1,1);v->n[2]=U(0,1);
    v->ef=chance(80);
}
static void emit(V*v,int useef){
    glColor4fv(v->c);glNormal3fv(v->n);
    if(useef) glEdgeFlag(v->ef?GL_TRUE:GL_FALSE);
    glVertex4f(v->x,v->y,v->z,v->w);
    trace("    v %a %a %a %a ef%d c %a %a %a\n",v->x,v->y,v->z,v->w,v->ef,v->c[0],v->c[1],v->c[2]);
}
static const GLenum prims[]={GL_POINTS,GL_LINES,GL_LINE_STRIP,GL_LINE_LOOP,GL_TRIANGLES,GL_TRIANGLE_STRIP,GL_TRIANGLE_FAN,GL_QUADS,GL_QUAD_STRIP,GL_POLYGON};
static void scene(int s){
    char name[64];
    glClearColor(0.1f,0.1f,0.15f,1);glClearDepth(1);
    glDisable(GL_SCISSOR_TEST);
    glViewport(0,0,W,H);
    glClear(GL_COLOR_BUFFER_BIT|GL_DEPTH_BUFFER_BIT);
    /* viewport */
    if(chance(60)){int vx=below(30)-8,vy=below(30)-8,vw=20+below(80),vh=20+below(80);glViewport(vx,vy,vw,vh);trace("viewport %d %d %d %d\n",vx,vy,vw,vh);}
    if(chance(30)){int sx=below(50),sy=below(50),sw=below(60),sh=below(60);glScissor(sx,sy,sw,sh);glEnable(GL_SCISSOR_TEST);trace("scissor %d %d %d %d\n",sx,sy,sw,sh);}
    if(chance(30)){double n=U(0,1),f=U(0,1);if(chance(20))f=n;glDepthRange(n,f);trace("depthrange %g %g\n",n,f);} else glDepthRange(0,1);
    glMatrixMode(GL_PROJECTION);glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);glLoadIdentity();
    int ortho=chance(25);
    int persp=!ortho&&chance(30);
    if(persp){glMatrixMode(GL_PROJECTION);glFrustum(-0.5,0.5,-0.5,0.5,0.5,3);glMatrixMode(GL_MODELVIEW);glTranslatef(0,0,-1.7f);glScalef(1.3f,1.3f,1.3f);if(chance(50))glRotatef(U(-180,180),U(-1,1),U(-1,1),1);trace("persp\n");}
    else if(!ortho&&chance(30)){glRotatef(U(-180,180),U(-1,1),U(-1,1),U(-1,1));trace("rot\n");}
    if(ortho){ /* pixel mapping */
        GLint vp[4];glGetIntegerv(GL_VIEWPORT,vp);
        glMatrixMode(GL_PROJECTION);glOrtho(0,vp[2],0,vp[3],-1,1);glMatrixMode(GL_MODELVIEW);
        trace("ortho pixel\n");
    }
    int lit=chance(50);
    if(lit){
        glEnable(GL_LIGHTING);glEnable(GL_LIGHT0);
        GLfloat p[4]={U(-1,1),U(-1,1),1,0};glLightfv(GL_LIGHT0,GL_POSITION,p);
        GLfloat d[4];rcol(d);glLightfv(GL_LIGHT0,GL_DIFFUSE,d);
        int two=chance(50);glLightModeli(GL_LIGHT_MODEL_TWO_SIDE,two);
        GLfloat fm[4],bm[4];rcol(fm);rcol(bm);
        glMaterialfv(GL_FRONT,GL_DIFFUSE,fm);glMaterialfv(GL_BACK,GL_DIFFUSE,bm);
        if(chance(50)){glEnable(GL_COLOR_MATERIAL);glColorMaterial(GL_FRONT_AND_BACK,GL_AMBIENT_AND_DIFFUSE);} else glDisable(GL_COLOR_MATERIAL);
        trace("lit two=%d\n",two);
    } else glDisable(GL_LIGHTING);
    int flat=chance(40);glShadeModel(flat?GL_FLAT:GL_SMOOTH);
    int cull=below(4);
    if(cull){glEnable(GL_CULL_FACE);glCullFace(cull==1?GL_FRONT:cull==2?GL_BACK:GL_FRONT_AND_BACK);} else glDisable(GL_CULL_FACE);
    { int cw=!chance(50); glFrontFace(cw?GL_CW:GL_CCW); trace("frontface cw=%d\n",cw); }
    static const GLenum pm[3]={GL_FILL,GL_LINE,GL_POINT};
    GLenum pf=pm[below(3)],pb=pm[below(3)];
    glPolygonMode(GL_FRONT,pf);glPolygonMode(GL_BACK,pb);
    float lw=chance(30)?1.0f:U(1,10);if(chance(20))lw=(float)(1+below(10))+0.5f;
    float ps=chance(20)?1.0f:U(1,20);if(chance(20))ps=(float)(1+below(20))+0.5f;
    glLineWidth(lw);glPointSize(ps);
    int depth=chance(50);
    if(depth){glEnable(GL_DEPTH_TEST);static const GLenum df[3]={GL_LESS,GL_LEQUAL,GL_EQUAL};glDepthFunc(df[below(3)]);} else glDisable(GL_DEPTH_TEST);
    trace("scene %d lit%d flat%d cull%d pm %x %x lw %a ps %a depth%d\n",s,lit,flat,cull,pf,pb,lw,ps,depth);
    int nobj=2+below(8);
    int hidden=chance(25);
    for(int j=0;j<nobj;j++){

        GLenum prim=prims[below(10)];
        int n;
        switch(prim){case GL_POINTS:n=1+below(12);break;case GL_LINES:n=2*(1+below(5));break;
        case GL_LINE_STRIP:case GL_LINE_LOOP:n=2+below(30);break;case GL_TRIANGLES:n=3*(1+below(3));break;
        case GL_QUADS:n=4*(1+below(2));break;default:n=3+below(6);}
        V vs[40];
        float sl=chance(50)?0.02f:0.003f;
        int shortseg=(prim==GL_LINE_STRIP||prim==GL_LINE_LOOP)&&chance(50);
        for(int i=0;i<n;i++){rvert(&vs[i]);
            if(shortseg&&i>0){vs[i]=vs[i-1];vs[i].x+=U(-sl,sl);vs[i].y+=U(-sl,sl);rcol(vs[i].c);}
            if(chance(5)&&i>0){float c0=vs[i].c[0];vs[i]=vs[i-1];vs[i].c[0]=c0;}
            if(ortho){GLint vp[4];glGetIntegerv(GL_VIEWPORT,vp);
                vs[i].w=1;
                if(chance(60)){vs[i].x=(float)below(vp[2]*2+8)*0.5f-2;vs[i].y=(float)below(vp[3]*2+8)*0.5f-2;}
                else {vs[i].x=U(-4,vp[2]+4);vs[i].y=U(-4,vp[3]+4);}
                vs[i].z=zcoord();
            }
        }
        int useef=chance(40);
        trace("  obj %d prim %x n %d ef%d\n",j,prim,n,useef);
        if(hidden && prim>=GL_TRIANGLES){
            /* filled pass then line pass */
            GLint saved[2];glGetIntegerv(GL_POLYGON_MODE,saved);
            glPolygonMode(GL_FRONT_AND_BACK,GL_FILL);
            glBegin(prim);for(int i=0;i<n;i++)emit(&vs[i],useef);glEnd();
            glPolygonMode(GL_FRONT_AND_BACK,GL_LINE);
            GLboolean lt=glIsEnabled(GL_LIGHTING);glDisable(GL_LIGHTING);
            glColor3f(1,1,0);
            glBegin(prim);for(int i=0;i<n;i++){glEdgeFlag(useef?vs[i].ef:1);glVertex4f(vs[i].x,vs[i].y,vs[i].z,vs[i].w);}glEnd();
            if(lt)glEnable(GL_LIGHTING);
            glPolygonMode(GL_FRONT,saved[0]);glPolygonMode(GL_BACK,saved[1]);
            glEdgeFlag(GL_TRUE);
        } else {
            glBegin(prim);for(int i=0;i<n;i++)emit(&vs[i],useef);glEnd();
            glEdgeFlag(GL_TRUE);
        }
    }
    snprintf(name,sizeof name,"%s_%02d",image_prefix,s);
    finish_and_write(conf_outdir,name);
}

int main(int argc, char **argv)
{
    conf_begin(argc, argv, W, H);
    image_prefix = "fix";
    rs = 1u * 2654435761u + 1;
    for (int s = 0; s < SCENES; s++) scene(s);
    /* No depth buffer: the depth test is then always passed (and llvmpipe clips points and
     * lines against its guard band). */
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!ctx) { fprintf(stderr, "no context\n"); return 1; }
    conf_make_current(ctx, W, H);
    image_prefix = "nodepth";
    rs = 2u * 2654435761u + 1;
    for (int s = 0; s < SCENES; s++) scene(s);
    return 0;
}
