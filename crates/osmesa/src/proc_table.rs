//! OSMesaGetProcAddress's table: every exported function, by name.
//!
//! The ABI test (tests/abi.rs) checks that this list is exactly the set of symbols the
//! library exports, so a new entry point must be added here.

use crate::gl_arrays::*;
use crate::gl_clip_planes::*;
use crate::gl_draw_multi::*;
use crate::gl_immediate::*;
use crate::gl_lists::*;
use crate::gl_pixels::*;
use crate::gl_query::*;
use crate::gl_raster_pos::*;
use crate::gl_secondary_color::*;
use crate::gl_state::*;
use crate::gl_tex_coords::*;
use crate::gl_unsupported::*;
use crate::osmesa_api::*;
use crate::types::OSMESAproc;

macro_rules! proc_table {
    ($($name:ident,)*) => {
        /// The names of all exported functions.
        pub const EXPORTED_NAMES: &[&str] = &[$(stringify!($name)),*];

        /// The address of the exported function `name`.
        pub fn lookup(name: &str) -> OSMESAproc {
            let f: *const () = match name {
                $(stringify!($name) => $name as *const (),)*
                _ => return None,
            };
            // SAFETY: `f` is one of our `extern "C"` functions; OSMESAproc is the C generic
            // function pointer type the caller casts back to the real prototype.
            Some(unsafe { std::mem::transmute::<*const (), unsafe extern "C" fn()>(f) })
        }
    };
}

proc_table! {
    // gl_arrays.rs
    glVertexPointer, glNormalPointer, glColorPointer, glIndexPointer, glEdgeFlagPointer,
    glEnableClientState, glDisableClientState, glPushClientAttrib, glPopClientAttrib, glDrawArrays,
    glDrawElements, glArrayElement, glInterleavedArrays, glGetPointerv,
    // gl_draw_multi.rs
    glDrawRangeElements, glMultiDrawArrays, glMultiDrawElements, glDrawRangeElementsEXT, glMultiDrawArraysEXT,
    glMultiDrawElementsEXT,
    // gl_immediate.rs
    glVertex2s, glVertex2sv, glVertex2i, glVertex2iv, glVertex2f, glVertex2fv, glVertex2d,
    glVertex2dv, glVertex3s, glVertex3sv, glVertex3i, glVertex3iv, glVertex3f, glVertex3fv,
    glVertex3d, glVertex3dv, glVertex4s, glVertex4sv, glVertex4i, glVertex4iv, glVertex4f,
    glVertex4fv, glVertex4d, glVertex4dv, glNormal3b, glNormal3bv, glNormal3s, glNormal3sv,
    glNormal3i, glNormal3iv, glNormal3f, glNormal3fv, glNormal3d, glNormal3dv, glColor3b,
    glColor3bv, glColor3s, glColor3sv, glColor3i, glColor3iv, glColor3f, glColor3fv, glColor3d,
    glColor3dv, glColor3ub, glColor3ubv, glColor3us, glColor3usv, glColor3ui, glColor3uiv,
    glColor4b, glColor4bv, glColor4s, glColor4sv, glColor4i, glColor4iv, glColor4f, glColor4fv,
    glColor4d, glColor4dv, glColor4ub, glColor4ubv, glColor4us, glColor4usv, glColor4ui,
    glColor4uiv, glIndexs, glIndexsv, glIndexi, glIndexiv, glIndexf, glIndexfv, glIndexd, glIndexdv,
    glIndexub, glIndexubv, glEdgeFlag, glEdgeFlagv, glRects, glRectsv, glRecti, glRectiv, glRectf,
    glRectfv, glRectd, glRectdv,
    // gl_lists.rs
    glGenLists, glNewList, glEndList, glCallList, glDeleteLists, glIsList, glListBase, glCallLists,
    // gl_pixels.rs
    glPixelStorei, glPixelStoref, glReadPixels,
    // gl_query.rs
    glGetBooleanv, glGetIntegerv, glGetFloatv, glGetDoublev, glIsEnabled, glGetError, glGetString,
    glGetLightfv, glGetLightiv, glGetMaterialfv, glGetMaterialiv,
    // gl_raster_pos.rs
    glBitmap, glPolygonStipple, glGetPolygonStipple, glRasterPos2s, glRasterPos2sv, glRasterPos2i, glRasterPos2iv, glRasterPos2f, glRasterPos2fv, glRasterPos2d, glRasterPos2dv, glRasterPos3s, glRasterPos3sv, glRasterPos3i, glRasterPos3iv, glRasterPos3f, glRasterPos3fv, glRasterPos3d, glRasterPos3dv, glRasterPos4s, glRasterPos4sv, glRasterPos4i, glRasterPos4iv, glRasterPos4f, glRasterPos4fv, glRasterPos4d, glRasterPos4dv, glWindowPos2s, glWindowPos2sv, glWindowPos2sARB, glWindowPos2svARB, glWindowPos2sMESA, glWindowPos2svMESA, glWindowPos2i, glWindowPos2iv, glWindowPos2iARB, glWindowPos2ivARB, glWindowPos2iMESA, glWindowPos2ivMESA, glWindowPos2f, glWindowPos2fv, glWindowPos2fARB, glWindowPos2fvARB, glWindowPos2fMESA, glWindowPos2fvMESA, glWindowPos2d, glWindowPos2dv, glWindowPos2dARB, glWindowPos2dvARB, glWindowPos2dMESA, glWindowPos2dvMESA, glWindowPos3s, glWindowPos3sv, glWindowPos3sARB, glWindowPos3svARB, glWindowPos3sMESA, glWindowPos3svMESA, glWindowPos3i, glWindowPos3iv, glWindowPos3iARB, glWindowPos3ivARB, glWindowPos3iMESA, glWindowPos3ivMESA, glWindowPos3f, glWindowPos3fv, glWindowPos3fARB, glWindowPos3fvARB, glWindowPos3fMESA, glWindowPos3fvMESA, glWindowPos3d, glWindowPos3dv, glWindowPos3dARB, glWindowPos3dvARB, glWindowPos3dMESA, glWindowPos3dvMESA,
    // gl_secondary_color.rs
    glSecondaryColor3b, glSecondaryColor3bv, glSecondaryColor3s, glSecondaryColor3sv, glSecondaryColor3i, glSecondaryColor3iv, glSecondaryColor3f, glSecondaryColor3fv,
    glSecondaryColor3d, glSecondaryColor3dv, glSecondaryColor3ub, glSecondaryColor3ubv, glSecondaryColor3us, glSecondaryColor3usv, glSecondaryColor3ui, glSecondaryColor3uiv, glSecondaryColorPointer,
    glSecondaryColor3bEXT, glSecondaryColor3bvEXT, glSecondaryColor3sEXT, glSecondaryColor3svEXT, glSecondaryColor3iEXT, glSecondaryColor3ivEXT,
    glSecondaryColor3fEXT, glSecondaryColor3fvEXT, glSecondaryColor3dEXT, glSecondaryColor3dvEXT, glSecondaryColor3ubEXT, glSecondaryColor3ubvEXT,
    glSecondaryColor3usEXT, glSecondaryColor3usvEXT, glSecondaryColor3uiEXT, glSecondaryColor3uivEXT, glSecondaryColorPointerEXT,
    // gl_state.rs
    glMaterialf, glMateriali, glMaterialfv, glMaterialiv, glLightf, glLighti, glLightfv, glLightiv,
    glLightModelf, glLightModeli, glLightModelfv, glLightModeliv, glColorMaterial, glShadeModel,
    glFrontFace, glCullFace, glPolygonMode, glPointSize, glLineStipple, glLineWidth, glPolygonOffset, glHint, glEnable, glDisable,
    glMatrixMode, glLoadIdentity, glLoadMatrixf, glLoadMatrixd, glMultMatrixf, glMultMatrixd,
    glLoadTransposeMatrixf, glLoadTransposeMatrixd, glMultTransposeMatrixf, glMultTransposeMatrixd,
    glPushMatrix, glPopMatrix, glTranslatef, glTranslated, glRotatef, glRotated, glScalef, glScaled,
    glFrustum, glOrtho, glViewport, glScissor, glClipPlane, glGetClipPlane, glDepthRange, glClear, glClearColor, glClearDepth, glClearIndex,
    glDepthFunc, glDepthMask, glBlendFunc, glBlendFuncSeparate, glBlendFuncSeparateEXT, glBlendEquation, glBlendEquationEXT,
    glBlendEquationSeparate, glBlendEquationSeparateEXT, glBlendColor, glBlendColorEXT, glFogf, glFogi, glFogfv, glFogiv, glAlphaFunc, glColorMask, glDrawBuffer, glReadBuffer, glPushAttrib, glPopAttrib, glBegin, glEnd,
    glFinish, glFlush,
    // gl_tex_coords.rs
    glTexCoord1s, glTexCoord1sv, glTexCoord1i, glTexCoord1iv, glTexCoord1f, glTexCoord1fv,
    glTexCoord1d, glTexCoord1dv, glTexCoord2s, glTexCoord2sv, glTexCoord2i, glTexCoord2iv,
    glTexCoord2f, glTexCoord2fv, glTexCoord2d, glTexCoord2dv, glTexCoord3s, glTexCoord3sv,
    glTexCoord3i, glTexCoord3iv, glTexCoord3f, glTexCoord3fv, glTexCoord3d, glTexCoord3dv,
    glTexCoord4s, glTexCoord4sv, glTexCoord4i, glTexCoord4iv, glTexCoord4f, glTexCoord4fv,
    glTexCoord4d, glTexCoord4dv, glMultiTexCoord1s, glMultiTexCoord1sv, glMultiTexCoord1sARB, glMultiTexCoord1svARB,
    glMultiTexCoord1i, glMultiTexCoord1iv, glMultiTexCoord1iARB, glMultiTexCoord1ivARB, glMultiTexCoord1f, glMultiTexCoord1fv,
    glMultiTexCoord1fARB, glMultiTexCoord1fvARB, glMultiTexCoord1d, glMultiTexCoord1dv, glMultiTexCoord1dARB, glMultiTexCoord1dvARB,
    glMultiTexCoord2s, glMultiTexCoord2sv, glMultiTexCoord2sARB, glMultiTexCoord2svARB, glMultiTexCoord2i, glMultiTexCoord2iv,
    glMultiTexCoord2iARB, glMultiTexCoord2ivARB, glMultiTexCoord2f, glMultiTexCoord2fv, glMultiTexCoord2fARB, glMultiTexCoord2fvARB,
    glMultiTexCoord2d, glMultiTexCoord2dv, glMultiTexCoord2dARB, glMultiTexCoord2dvARB, glMultiTexCoord3s, glMultiTexCoord3sv,
    glMultiTexCoord3sARB, glMultiTexCoord3svARB, glMultiTexCoord3i, glMultiTexCoord3iv, glMultiTexCoord3iARB, glMultiTexCoord3ivARB,
    glMultiTexCoord3f, glMultiTexCoord3fv, glMultiTexCoord3fARB, glMultiTexCoord3fvARB, glMultiTexCoord3d, glMultiTexCoord3dv,
    glMultiTexCoord3dARB, glMultiTexCoord3dvARB, glMultiTexCoord4s, glMultiTexCoord4sv, glMultiTexCoord4sARB, glMultiTexCoord4svARB,
    glMultiTexCoord4i, glMultiTexCoord4iv, glMultiTexCoord4iARB, glMultiTexCoord4ivARB, glMultiTexCoord4f, glMultiTexCoord4fv,
    glMultiTexCoord4fARB, glMultiTexCoord4fvARB, glMultiTexCoord4d, glMultiTexCoord4dv, glMultiTexCoord4dARB, glMultiTexCoord4dvARB,
    glTexCoordPointer, glClientActiveTexture, glClientActiveTextureARB, glActiveTexture, glActiveTextureARB,
    // gl_unsupported.rs
    glEvalCoord1f, glEvalCoord2f, glEvalMesh1, glEvalMesh2, glEvalPoint1,
    glEvalPoint2, glMap1f, glMap2f, glMapGrid1f, glMapGrid2f, glMapGrid2d, glGetTexLevelParameteriv,
    glTexImage1D, glTexImage2D, glTexImage3D,
    // osmesa_api.rs
    OSMesaCreateContext, OSMesaCreateContextExt, OSMesaCreateContextAttribs, OSMesaDestroyContext,
    OSMesaMakeCurrent, OSMesaGetCurrentContext, OSMesaPixelStore, OSMesaGetIntegerv,
    OSMesaGetDepthBuffer, OSMesaGetColorBuffer, OSMesaGetProcAddress, OSMesaColorClamp,
    OSMesaPostprocess,
}
