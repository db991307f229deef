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

/// Which colours the vertices of a draw carry themselves: in Mesa, the attributes of the draw.
/// A colour they do not carry is the current one, the same for the whole draw.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DrawColors {
    /// Per-vertex primary colours (glColor between Begin and End, a colour array).
    pub primary: bool,
    /// Per-vertex secondary colours (glSecondaryColor between Begin and End, a secondary
    /// colour array).
    pub secondary: bool,
}

impl DrawColors {
    /// Both per vertex: what any draw may assume (outside draws).
    pub const PER_VERTEX: DrawColors = DrawColors { primary: true, secondary: true };
}

/// Mesa's pending immediate-mode attributes, as far as materials and COLOR_MATERIAL see them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MaterialFlush {
    /// glMaterial values since the last full flush: [front, back] × [`TrackableParam`].
    pending: [[Option<Vec4>; 4]; 2],
    /// A glColor since the last full flush (the draws' vertices then carry a colour).
    color_given: bool,
    /// A glSecondaryColor since the last full flush (likewise, the draws' secondary colours).
    secondary_color_given: bool,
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
            secondary_color_given: false,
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

    /// glSecondaryColor.
    pub fn secondary_color_given(&mut self) {
        self.attrib_given(false);
        self.secondary_color_given = true;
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

    /// The colours the vertices of an immediate-mode draw carry (Mesa's vertex format).
    pub fn draw_colors(&self) -> DrawColors {
        DrawColors { primary: self.color_given, secondary: self.secondary_color_given }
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
        let [front, back] = &mut self.base;
        cm.apply_both(color, front, back);
        self.settle(lighting, color);
    }

    /// [`MaterialFlush::settle`] for colour `color` when `lighting` is what settle gave for an
    /// earlier colour with this same flush state: false, changing nothing, unless the result
    /// differs only in the tracked parameters, which `color` then replaces. That is when
    /// `color` differs from the last copied colour (settle then latches it over everything
    /// tracked); the untracked parameters are settle's already, as nothing else changed.
    pub fn settle_new_color(&self, lighting: &mut LightingState, color: Vec4) -> bool {
        if !(self.color_given && color != self.copied_color) {
            return false;
        }
        let cm = lighting.color_material;
        cm.apply_both(color, &mut lighting.front, &mut lighting.back);
        true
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
        // A colour that differs from the last copied one latches over everything tracked.
        self.settle_new_color(lighting, color);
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

    /// Run `f` (which draws vertices carrying `colors`) as Mesa would: lit as
    /// [`Context::light_like_mesa`] lights them, and rasterized with a constant colour where
    /// Mesa's is one (see `fragment_state`).
    pub(crate) fn draw_like_mesa<R>(&mut self, colors: DrawColors, f: impl FnOnce(&mut Context) -> R) -> R {
        self.draw_colors = colors;
        let result = self.light_like_mesa(colors.primary, f);
        self.draw_colors = DrawColors::PER_VERTEX;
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

    /// One call of the sequences below.
    #[derive(Clone, Debug)]
    enum Call {
        Begin,
        End,
        Color(usize),
        Vertex(f32),
        Material { back: bool, pname: usize, value: usize },
        GetMaterial,
        ColorMaterial { face: usize, mode: usize },
        Toggle,
        List,
    }

    fn call() -> impl proptest::strategy::Strategy<Value = Call> {
        use proptest::prelude::*;
        prop_oneof![
            2 => Just(Call::Begin),
            2 => Just(Call::End),
            8 => (0..PALETTE.len()).prop_map(Call::Color),
            4 => (-1.0f32..1.0).prop_map(Call::Vertex),
            2 => (any::<bool>(), 0..5usize, 0..PALETTE.len()).prop_map(|(back, pname, value)| Call::Material { back, pname, value }),
            1 => Just(Call::GetMaterial),
            1 => (0..3usize, 0..5usize).prop_map(|(face, mode)| Call::ColorMaterial { face, mode }),
            1 => Just(Call::Toggle),
            1 => Just(Call::List),
        ]
    }

    /// Colours, with the initial current colour (the first copied one) among them.
    const PALETTE: [[f32; 4]; 4] = [[1.0, 1.0, 1.0, 1.0], [0.2, 0.4, 0.6, 1.0], [0.9, 0.1, 0.3, 0.5], [0.0, 0.7, 0.2, 1.0]];
    const PNAMES: [u32; 5] = [gl::AMBIENT, gl::DIFFUSE, gl::SPECULAR, gl::EMISSION, gl::AMBIENT_AND_DIFFUSE];
    const FACES: [u32; 3] = [gl::FRONT, gl::BACK, gl::FRONT_AND_BACK];

    /// Run `calls` on `ctx`, its colours through the immediate-mode fast path (`fast`) or as
    /// commands (each settles the materials in full); the lighting state after each call.
    fn run(ctx: &mut crate::Context, calls: &[Call], fast: bool) -> Vec<LightingState> {
        use crate::command::Command;
        ctx.gl_new_list(1, gl::COMPILE);
        ctx.gl_color4f(0.3, 0.3, 0.8, 1.0);
        ctx.gl_materialfv(gl::FRONT, gl::SPECULAR, &[0.5, 0.5, 0.5, 1.0]);
        ctx.gl_color4f(0.6, 0.2, 0.2, 1.0);
        ctx.gl_end_list();
        ctx.gl_enable(gl::LIGHTING);
        ctx.gl_enable(gl::LIGHT0);
        ctx.gl_enable(gl::COLOR_MATERIAL);
        let mut states = Vec::new();
        for c in calls {
            match *c {
                Call::Begin => ctx.gl_begin(gl::TRIANGLES),
                Call::End => ctx.gl_end(),
                Call::Color(i) => {
                    let [r, g, b, a] = PALETTE[i];
                    if fast {
                        ctx.gl_color4f(r, g, b, a);
                    } else {
                        let _ = ctx.submit(Command::Color(Vec4::new(r, g, b, a)));
                    }
                }
                Call::Vertex(x) => {
                    ctx.gl_normal3f(x, 0.5, 1.0);
                    ctx.gl_vertex4f(x, -x, 0.0, 1.0);
                }
                Call::Material { back, pname, value } => {
                    ctx.gl_materialfv(if back { gl::BACK } else { gl::FRONT }, PNAMES[pname], &PALETTE[value])
                }
                Call::GetMaterial => {
                    let mut out = [0.0; 4];
                    ctx.gl_get_materialfv(gl::FRONT, gl::DIFFUSE, &mut out);
                }
                Call::ColorMaterial { face, mode } => ctx.gl_color_material(FACES[face], PNAMES[mode]),
                Call::Toggle => {
                    if ctx.lighting_state().color_material.enabled {
                        ctx.gl_disable(gl::COLOR_MATERIAL)
                    } else {
                        ctx.gl_enable(gl::COLOR_MATERIAL)
                    }
                }
                Call::List => ctx.gl_call_list(1),
            }
            states.push(*ctx.lighting_state());
        }
        ctx.gl_end();
        ctx.finish();
        states
    }

    /// The case where the last copied colour matters: a glMaterial of a tracked parameter
    /// given while COLOR_MATERIAL is off survives its enabling and becomes Mesa's material at
    /// glBegin; inside, a colour equal to the copied one (the initial white) brings it back
    /// instead of latching (diffuse 0.9, 0.1, 0.3 after the last call, not white).
    #[test]
    fn a_colour_equal_to_the_copied_one_brings_the_material_back() {
        let calls = [
            Call::Toggle,
            Call::Material { back: false, pname: 1, value: 2 },
            Call::Toggle,
            Call::Begin,
            Call::Color(1),
            Call::Color(0),
        ];
        let (mut fast, mut full) = (crate::Context::new(8, 8).unwrap(), crate::Context::new(8, 8).unwrap());
        let states = run(&mut fast, &calls, true);
        assert_eq!(states.last().unwrap().front.diffuse, Vec4::from(PALETTE[2]));
        assert_eq!(states, run(&mut full, &calls, false));
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(400))]
        /// The fast path's cheap settle of a colour that follows a settled one gives, after
        /// every call, the materials a full settle gives, and the same image.
        #[test]
        fn colours_settled_cheaply_are_settled_in_full(calls in proptest::collection::vec(call(), 1..60)) {
            let (mut fast, mut full) = (crate::Context::new(8, 8).unwrap(), crate::Context::new(8, 8).unwrap());
            proptest::prop_assert_eq!(run(&mut fast, &calls, true), run(&mut full, &calls, false));
            proptest::prop_assert_eq!(fast.framebuffer().color(), full.framebuffer().color());
        }
    }
}
