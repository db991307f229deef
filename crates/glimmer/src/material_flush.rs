//! Mesa llvmpipe's deferred glMaterial/glColor, and why glEnable(GL_COLOR_MATERIAL) may not latch.
//!
//! §2.14.3 reads: once COLOR_MATERIAL is enabled the tracked parameters equal the current colour.
//! glimmer follows Mesa 22.3.6 llvmpipe instead, because classic programs (the Red Book colormat.c:
//! glMaterial(DIFFUSE) then glColorMaterial + glEnable at init, no glColor) look different there.
//! What Mesa does, as measured with OSMesa (conformance/programs/quirk_colormat_latch.c,
//! tests/color_material_mesa.rs):
//!
//! - glMaterial / glColor / glNormal are kept as *pending* attributes ("P") and copied into the
//!   lighting state at a flush. A colour that differs from the last copied one re-latches the
//!   tracked parameters *after* the pending materials are copied; an equal colour does not.
//! - A partial flush (glEnable/glDisable(COLOR_MATERIAL), glColorMaterial while enabled,
//!   glPushAttrib, glGet of a current attribute) copies P but keeps it, and marks the context
//!   "stored". A full flush (any state-changing call while "stored", glGetMaterial, glBegin when P
//!   holds attributes but no vertex, glEndList, glFinish) copies P and empties it. A draw also
//!   marks "stored". glNewList and glCallList do a partial flush.
//! - glEnable(COLOR_MATERIAL) full-flushes only if "stored", then latches the current colour. If P
//!   still holds a glMaterial of a tracked parameter, the next copy puts that value back: the
//!   glMaterial wins over the latch until a glColor with a new value (the same holds for
//!   glColorMaterial while enabled, and for values glPopAttrib restores).
//! - A draw whose vertices carry no colour (no glColor since the last full flush) is lit with the
//!   material state, not with the colour: that is where the stale glMaterial shows.
//!
//! glimmer applies every value at once and keeps here just what is needed to redo those copies
//! eagerly ([`MaterialFlush::settle`]), so queries and draws see what Mesa shows after its flush.

use glimmer_state::{ColorMaterial, ColorMaterialMode, Face, LightingState, Material, Vec4};

use crate::Context;

/// The four parameters COLOR_MATERIAL can track (shininess and colour indexes cannot).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TrackableParam {
    Emission,
    Ambient,
    Diffuse,
    Specular,
}

impl TrackableParam {
    const ALL: [TrackableParam; 4] =
        [TrackableParam::Emission, TrackableParam::Ambient, TrackableParam::Diffuse, TrackableParam::Specular];

    /// The trackable parameters a glMaterial pname sets (none for SHININESS / COLOR_INDEXES).
    pub fn of_pname(pname: u32) -> &'static [TrackableParam] {
        use glimmer_state::gl;
        match pname {
            gl::EMISSION => &[TrackableParam::Emission],
            gl::AMBIENT => &[TrackableParam::Ambient],
            gl::DIFFUSE => &[TrackableParam::Diffuse],
            gl::SPECULAR => &[TrackableParam::Specular],
            gl::AMBIENT_AND_DIFFUSE => &[TrackableParam::Ambient, TrackableParam::Diffuse],
            _ => &[],
        }
    }

    fn of_mode(mode: ColorMaterialMode) -> &'static [TrackableParam] {
        match mode {
            ColorMaterialMode::Emission => &[TrackableParam::Emission],
            ColorMaterialMode::Ambient => &[TrackableParam::Ambient],
            ColorMaterialMode::Diffuse => &[TrackableParam::Diffuse],
            ColorMaterialMode::Specular => &[TrackableParam::Specular],
            ColorMaterialMode::AmbientAndDiffuse => &[TrackableParam::Ambient, TrackableParam::Diffuse],
        }
    }

    fn slot(self, m: &mut Material) -> &mut Vec4 {
        match self {
            TrackableParam::Emission => &mut m.emission,
            TrackableParam::Ambient => &mut m.ambient,
            TrackableParam::Diffuse => &mut m.diffuse,
            TrackableParam::Specular => &mut m.specular,
        }
    }

    fn index(self) -> usize {
        self as usize
    }
}

/// True if COLOR_MATERIAL (enabled) tracks `param` of the face `front` selects.
pub fn is_tracked(cm: &ColorMaterial, front: bool, param: TrackableParam) -> bool {
    let face = if front { cm.face.includes_front() } else { cm.face.includes_back() };
    cm.enabled && face && TrackableParam::of_mode(cm.mode).contains(&param)
}

/// Mesa's pending immediate-mode attributes, as far as materials and COLOR_MATERIAL see them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MaterialFlush {
    /// glMaterial values since the last full flush: [front, back] × [`TrackableParam`].
    pending: [[Option<Vec4>; 4]; 2],
    /// A glColor since the last full flush (the draws' vertices then carry a colour).
    color_given: bool,
    /// Any attribute since the last full flush (Mesa's vertex size is not zero).
    attribs_given: bool,
    /// Attributes given since the last copy (Mesa's FLUSH_UPDATE_CURRENT).
    uncopied: bool,
    /// A vertex since the last full flush.
    vertex_given: bool,
    /// Mesa's FLUSH_STORED_VERTICES: the next state change does a full flush.
    stored: bool,
    /// The colour as of the last copy (Mesa's ctx->Current colour).
    copied_color: Vec4,
    /// Mesa's own [front, back] materials: as of the last copy, then latched or restored.
    base: [Material; 2],
}

impl Default for MaterialFlush {
    fn default() -> Self {
        MaterialFlush {
            pending: [[None; 4]; 2],
            color_given: false,
            attribs_given: false,
            uncopied: false,
            vertex_given: false,
            stored: false,
            // §2.7: the initial current colour.
            copied_color: Vec4::ONE,
            base: [Material::default(); 2],
        }
    }
}

impl MaterialFlush {
    /// A glMaterial call has set `params` of `face` (after the tracked parts were dropped).
    pub fn material_given(&mut self, face: Face, params: &[TrackableParam], lighting: &LightingState) {
        self.attribs_given = true;
        self.uncopied = true;
        let cm = &lighting.color_material;
        for (f, front) in [(0, true), (1, false)] {
            let on_face = if front { face.includes_front() } else { face.includes_back() };
            if !on_face {
                continue;
            }
            let mut material = if front { lighting.front } else { lighting.back };
            for &p in params {
                if !is_tracked(cm, front, p) {
                    self.pending[f][p.index()] = Some(*p.slot(&mut material));
                }
            }
        }
    }

    /// glColor (or glNormal etc. with `is_color` false).
    pub fn attrib_given(&mut self, is_color: bool) {
        self.attribs_given = true;
        self.uncopied = true;
        self.color_given |= is_color;
    }

    pub fn vertex_given(&mut self) {
        self.attrib_given(false);
        self.vertex_given = true;
    }

    /// glEnd of a primitive with vertices: Mesa keeps them stored.
    pub fn primitive_ended(&mut self) {
        self.stored = true;
    }

    pub fn stored(&self) -> bool {
        self.stored
    }

    /// True if the draw's vertices carry a colour; otherwise Mesa lights them with the material
    /// state even while COLOR_MATERIAL is enabled.
    pub fn draw_has_colors(&self) -> bool {
        self.color_given
    }

    /// Mesa's materials (what glPushAttrib saves).
    pub fn mesa_materials(&self) -> [Material; 2] {
        self.base
    }

    /// Mesa's FLUSH_CURRENT: copy the pending values (`lighting` already holds them), keep them.
    pub fn flush_current(&mut self, lighting: &LightingState, color: Vec4) {
        if self.uncopied {
            self.copied(lighting, color);
            self.uncopied = false;
            self.stored = true;
        }
    }

    /// Mesa's FLUSH_VERTICES: a full flush if anything is stored.
    pub fn flush_vertices(&mut self, lighting: &LightingState, color: Vec4) {
        if self.stored {
            self.full_flush(lighting, color);
        }
    }

    /// glBegin: Mesa flushes attributes given outside Begin/End before the first vertex.
    pub fn begin(&mut self, lighting: &LightingState, color: Vec4) {
        if self.attribs_given && !self.vertex_given {
            self.full_flush(lighting, color);
        }
    }

    fn full_flush(&mut self, lighting: &LightingState, color: Vec4) {
        *self = MaterialFlush::default();
        self.copied(lighting, color);
    }

    fn copied(&mut self, lighting: &LightingState, color: Vec4) {
        self.copied_color = color;
        self.base = [lighting.front, lighting.back];
    }

    /// glEnable(COLOR_MATERIAL) / glColorMaterial while enabled, after Mesa's flushes: the tracked
    /// parameters take `color`, then the pending glMaterial values come back over them.
    pub fn latch(&mut self, lighting: &mut LightingState, color: Vec4) {
        let cm = lighting.color_material;
        cm.apply(color, &mut self.base[0], true);
        cm.apply(color, &mut self.base[1], false);
        self.settle(lighting, color);
    }

    /// glPopAttrib has restored `lighting`; pending glMaterial values still come back over it.
    pub fn restored(&mut self, lighting: &mut LightingState, color: Vec4) {
        self.base = [lighting.front, lighting.back];
        self.settle(lighting, color);
    }

    /// Make `lighting` what Mesa's next copy of the pending values gives: tracked parameters as
    /// Mesa holds them, the pending glMaterial values over them, and a colour that differs from the
    /// last copied one latched over everything tracked.
    pub fn settle(&self, lighting: &mut LightingState, color: Vec4) {
        let cm = lighting.color_material;
        for (f, material) in [&mut lighting.front, &mut lighting.back].into_iter().enumerate() {
            for p in TrackableParam::ALL {
                if is_tracked(&cm, f == 0, p) {
                    let mut base = self.base[f];
                    *p.slot(material) = *p.slot(&mut base);
                }
                if let Some(v) = self.pending[f][p.index()] {
                    *p.slot(material) = v;
                }
            }
        }
        if self.color_given && color != self.copied_color {
            cm.apply(color, &mut lighting.front, true);
            cm.apply(color, &mut lighting.back, false);
        }
    }
}

/// The flushes Mesa does around a call (see the module comment).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MesaFlush {
    /// FLUSH_VERTICES then FLUSH_CURRENT (glGetMaterial).
    Full,
    /// FLUSH_CURRENT (glGet of a current attribute, glPushAttrib).
    Current,
    /// FLUSH_VERTICES (state changes, glFinish).
    Vertices,
}

impl Context {
    pub(crate) fn material_flush_stored(&self) -> bool {
        self.material_flush.stored()
    }

    /// Run Mesa's flush of pending attributes that precedes a call.
    pub(crate) fn mesa_flush(&mut self, kind: MesaFlush) {
        if self.begin_mode.is_some() {
            return; // Mesa does not flush between Begin and End
        }
        let (lighting, color) = (&self.state.lighting.lighting, self.state.current.color);
        if kind != MesaFlush::Current {
            self.material_flush.flush_vertices(lighting, color);
        }
        if kind != MesaFlush::Vertices {
            self.material_flush.flush_current(lighting, color);
        }
    }

    /// glBegin's flush of attributes given outside Begin/End.
    pub(crate) fn mesa_begin(&mut self) {
        self.material_flush.begin(&self.state.lighting.lighting, self.state.current.color);
    }

    /// Redo Mesa's copy of the pending values into the lighting state (see [`MaterialFlush::settle`]).
    pub(crate) fn settle_materials(&mut self) {
        self.material_flush.settle(&mut self.state.lighting.lighting, self.state.current.color);
    }

    /// The COLOR_MATERIAL latch, as Mesa does it (see [`MaterialFlush::latch`]).
    pub(crate) fn latch_color_material(&mut self) {
        self.material_flush.latch(&mut self.state.lighting.lighting, self.state.current.color);
    }

    /// Run `f` (which lights vertices) as Mesa would: vertices that carry no colour of their own
    /// are lit with the material state, COLOR_MATERIAL or not.
    pub(crate) fn light_like_mesa<R>(&mut self, has_colors: bool, f: impl FnOnce(&mut Context) -> R) -> R {
        let enabled = self.state.lighting.lighting.color_material.enabled;
        if has_colors || !enabled {
            return f(self);
        }
        self.state.lighting.lighting.color_material.enabled = false;
        let result = f(self);
        self.state.lighting.lighting.color_material.enabled = enabled;
        result
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glimmer_state::gl;

    fn lighting_with(cm_face: Face, mode: ColorMaterialMode, enabled: bool) -> LightingState {
        LightingState { color_material: ColorMaterial { enabled, face: cm_face, mode }, ..Default::default() }
    }

    #[test]
    fn pending_material_beats_a_latch_until_a_new_colour() {
        let mut l = lighting_with(Face::Front, ColorMaterialMode::Diffuse, false);
        let mut f = MaterialFlush::default();
        let half = Vec4::new(0.5, 0.5, 0.5, 1.0);
        l.front.diffuse = half;
        f.material_given(Face::Front, TrackableParam::of_pname(gl::DIFFUSE), &l);
        // glEnable: nothing stored, so only a partial copy; the latch is undone by the pending value.
        f.flush_vertices(&l, Vec4::ONE);
        f.flush_current(&l, Vec4::ONE);
        l.color_material.enabled = true;
        f.latch(&mut l, Vec4::ONE);
        assert_eq!(l.front.diffuse, half);
        // The same colour again changes nothing; a new one re-latches.
        f.attrib_given(true);
        f.settle(&mut l, Vec4::ONE);
        assert_eq!(l.front.diffuse, half);
        let c = Vec4::new(0.1, 0.2, 0.3, 1.0);
        f.settle(&mut l, c);
        assert_eq!(l.front.diffuse, c);
    }

    #[test]
    fn a_stored_draw_makes_the_latch_work() {
        let mut l = lighting_with(Face::Front, ColorMaterialMode::Diffuse, false);
        let mut f = MaterialFlush::default();
        f.vertex_given();
        f.primitive_ended();
        l.front.diffuse = Vec4::new(0.5, 0.5, 0.5, 1.0);
        f.material_given(Face::Front, TrackableParam::of_pname(gl::DIFFUSE), &l);
        f.flush_vertices(&l, Vec4::ONE);
        f.flush_current(&l, Vec4::ONE);
        l.color_material.enabled = true;
        f.latch(&mut l, Vec4::ONE);
        assert_eq!(l.front.diffuse, Vec4::ONE);
    }

    #[test]
    fn tracked_parts_of_a_material_call_are_not_pending() {
        let l = lighting_with(Face::FrontAndBack, ColorMaterialMode::AmbientAndDiffuse, true);
        let mut f = MaterialFlush::default();
        f.material_given(Face::FrontAndBack, TrackableParam::of_pname(gl::AMBIENT_AND_DIFFUSE), &l);
        assert_eq!(f.pending, [[None; 4]; 2]);
    }
}
