//! Display lists store each glBegin … glEnd made only of glNormal and glVertex calls as one
//! [`VertexRun`]: the positions and normals as arrays, appended to the vertex batch in bulk
//! when the list is called, instead of one stored command (and one dispatch) per call.
//!
//! A run whose calls repeat a vertex (same position, same normal: a mesh sent as
//! GL_TRIANGLES, as model viewers do) keeps each distinct vertex once and draws them through
//! indices, so that each is transformed and lit once per call of the list instead of once
//! per triangle using it. The vertices are equal in everything lighting reads (the colour
//! and edge flag are the current ones for the whole run), so the image is the same.
//!
//! Replaying a run has exactly the effects of replaying its calls: Begin and End run as
//! commands (with their errors, e.g. a Begin inside Begin/End); each vertex takes the normal of
//! the last glNormal before it in the run, or the current normal at call time if none came
//! before it; the current colour and edge flag (no call in a run changes them); the current
//! normal ends as the run's last glNormal; and the pending-attribute flags of
//! `material_flush` are set as the calls set them (they are plain flags, so once is the same).

use std::collections::HashMap;
use std::sync::Arc;

use glimmer_state::{Vec3, Vec4};

use crate::Context;
use crate::command::Command;

/// One compiled glBegin(mode) … glEnd with only glNormal / glVertex calls in between.
#[derive(Debug, Clone, PartialEq)]
pub struct VertexRun {
    mode: u32,
    positions: Vec<Vec4>,
    /// The normal of each vertex from `first_with_normal` on (earlier ones take the current
    /// normal when the list is called).
    normals: Vec<Vec3>,
    first_with_normal: usize,
    /// The last glNormal of the run, if any.
    last_normal: Option<Vec3>,
    /// When the calls repeat vertices: for each glVertex in call order, the index of its
    /// vertex in `positions` (which then holds each distinct vertex once, in order of first
    /// use; `normals` and `first_with_normal` likewise).
    indices: Option<Arc<[u32]>>,
}

/// One entry of a compiled display list.
#[derive(Debug, Clone, PartialEq)]
pub enum ListItem {
    Call(Command),
    Vertices(VertexRun),
}

/// Runs shorter than this stay as separate commands (bulk appends would not pay).
const MIN_RUN_VERTICES: usize = 4;

/// The list's commands with each Begin/Normal/Vertex/End run of at least
/// [`MIN_RUN_VERTICES`] vertices compiled into a [`VertexRun`].
pub fn compile(commands: Vec<Command>) -> Vec<ListItem> {
    let mut out = Vec::with_capacity(commands.len());
    let mut i = 0;
    while i < commands.len() {
        if let Command::Begin(mode) = commands[i]
            && let Some((run, len)) = run_at(mode, &commands[i + 1..])
        {
            out.push(ListItem::Vertices(run));
            i += 1 + len;
            continue;
        }
        out.push(ListItem::Call(commands[i].clone()));
        i += 1;
    }
    out
}

/// The run after a Begin(mode), and how many commands it takes (End included), if the
/// commands up to the next End are all Normal / Vertex and include enough vertices.
fn run_at(mode: u32, rest: &[Command]) -> Option<(VertexRun, usize)> {
    let end = rest.iter().position(|c| !matches!(c, Command::Normal(_) | Command::Vertex(_)))?;
    if rest[end] != Command::End {
        return None;
    }
    let body = &rest[..end];
    let vertices = body.iter().filter(|c| matches!(c, Command::Vertex(_))).count();
    if vertices < MIN_RUN_VERTICES {
        return None;
    }
    let mut run = VertexRun {
        mode,
        positions: Vec::with_capacity(vertices),
        normals: Vec::with_capacity(vertices),
        first_with_normal: 0,
        last_normal: None,
        indices: None,
    };
    for c in body {
        match *c {
            Command::Normal(n) => run.last_normal = Some(n),
            Command::Vertex(v) => {
                match run.last_normal {
                    Some(n) => run.normals.push(n),
                    None => run.first_with_normal += 1,
                }
                run.positions.push(v);
            }
            // (the body holds only Normal and Vertex)
            _ => {}
        }
    }
    run.deduplicate();
    Some((run, end + 1))
}

impl VertexRun {
    /// Keep each distinct vertex once (equal position and normal bits, or equal position
    /// among the vertices that take the current normal), with the indices of the calls'
    /// vertices into them, if some vertex repeats.
    fn deduplicate(&mut self) {
        let n = self.positions.len();
        let mut seen: HashMap<([u32; 4], Option<[u32; 3]>), u32> = HashMap::with_capacity(n);
        let (mut positions, mut normals, mut first_with_normal) = (Vec::new(), Vec::new(), 0);
        let mut indices = Vec::with_capacity(n);
        for (i, p) in self.positions.iter().enumerate() {
            let normal = i.checked_sub(self.first_with_normal).map(|j| self.normals[j]);
            let key = (p.to_array().map(f32::to_bits), normal.map(|m| m.to_array().map(f32::to_bits)));
            let index = *seen.entry(key).or_insert_with(|| {
                positions.push(*p);
                match normal {
                    Some(m) => normals.push(m),
                    // (vertices taking the current normal all come first)
                    None => first_with_normal += 1,
                }
                (positions.len() - 1) as u32
            });
            indices.push(index);
        }
        if positions.len() < n {
            (self.positions, self.normals, self.first_with_normal) = (positions, normals, first_with_normal);
            self.indices = Some(indices.into());
        }
    }

    /// Vertex `i` of the distinct ones: its position and normal (`current` for the first
    /// `first_with_normal`).
    fn vertex(&self, i: usize, current: Vec3) -> (Vec4, Vec3) {
        let normal = i.checked_sub(self.first_with_normal).map_or(current, |j| self.normals[j]);
        (self.positions[i], normal)
    }
}

impl Context {
    /// glCallList's replay of one run: what its Begin, Normal, Vertex and End calls would do.
    pub(crate) fn replay_vertex_run(&mut self, run: &VertexRun) {
        let outside = self.begin_mode.is_none();
        let _ = self.execute_recording_error(Command::Begin(run.mode));
        // A Begin that succeeded started an empty batch: the run's indices index it.
        let fresh = outside && self.begin_mode.is_some();
        if run.last_normal.is_some() {
            self.material_flush.attrib_given(false);
        }
        // A vertex outside Begin/End (here: after a failed Begin) does nothing.
        if self.begin_mode.is_some() {
            self.material_flush.vertex_given();
            let c = self.state.current;
            let b = &mut self.batch;
            let n = match &run.indices {
                // After a failed Begin (inside an outer Begin/End) the vertices join the outer
                // primitive in call order.
                Some(indices) if !fresh => {
                    for &i in indices.iter() {
                        let (p, normal) = run.vertex(i as usize, c.normal.into());
                        b.object.push(p);
                        b.normals.push(normal);
                    }
                    indices.len()
                }
                _ => {
                    b.object.extend_from_slice(&run.positions);
                    b.normals.extend(std::iter::repeat_n(Vec3::from(c.normal), run.first_with_normal));
                    b.normals.extend_from_slice(&run.normals);
                    if fresh {
                        self.end_indices = run.indices.clone();
                    }
                    run.positions.len()
                }
            };
            b.colors.extend(std::iter::repeat_n(c.color, n));
            b.edge_flags.extend(std::iter::repeat_n(c.edge_flag, n));
        }
        if let Some(n) = run.last_normal {
            self.state.current.normal = n.into();
        }
        let _ = self.execute_recording_error(Command::End);
        self.end_indices = None;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f32) -> Command {
        Command::Vertex(Vec4::new(x, 0.0, 0.0, 1.0))
    }

    fn n(z: f32) -> Command {
        Command::Normal(Vec3::new(0.0, 0.0, z))
    }

    /// Repeated vertices are kept once, with indices in call order; vertices taking the
    /// current normal are only merged with each other.
    #[test]
    fn repeated_vertices_are_kept_once() {
        let commands = vec![
            Command::Begin(4),
            v(0.0),
            v(1.0),
            v(0.0),
            n(1.0),
            v(0.0),
            v(1.0),
            v(0.0),
            n(-1.0),
            v(1.0),
            Command::End,
        ];
        let items = compile(commands);
        let ListItem::Vertices(run) = &items[0] else { panic!("a run") };
        // Distinct: x=0 and x=1 without a normal; x=0 and x=1 with +z; x=1 with −z.
        assert_eq!(run.positions.iter().map(|p| p.x).collect::<Vec<_>>(), vec![0.0, 1.0, 0.0, 1.0, 1.0]);
        assert_eq!(run.first_with_normal, 2);
        assert_eq!(run.normals, vec![Vec3::Z, Vec3::Z, -Vec3::Z]);
        assert_eq!(run.indices.as_deref(), Some(&[0, 1, 0, 2, 3, 2, 4][..]));
        // Every call's vertex is the distinct vertex its index names.
        let current = Vec3::new(0.0, 1.0, 0.0);
        let expected = [(0.0, current), (1.0, current), (0.0, current), (0.0, Vec3::Z), (1.0, Vec3::Z), (0.0, Vec3::Z), (1.0, -Vec3::Z)];
        for (&i, (x, normal)) in run.indices.as_deref().unwrap().iter().zip(expected) {
            assert_eq!(run.vertex(i as usize, current), (Vec4::new(x, 0.0, 0.0, 1.0), normal));
        }
    }

    #[test]
    fn runs_keep_each_vertex_normal_and_leave_other_commands() {
        let commands = vec![
            Command::Enable(7),
            Command::Begin(4),
            v(0.0),
            n(1.0),
            v(1.0),
            v(2.0),
            n(-1.0),
            v(3.0),
            n(0.5),
            Command::End,
            // Too short: stays as commands.
            Command::Begin(4),
            v(0.0),
            v(1.0),
            v(2.0),
            Command::End,
            // A colour inside: not a run.
            Command::Begin(4),
            v(0.0),
            Command::Color(Vec4::ONE),
            v(1.0),
            v(2.0),
            v(3.0),
            Command::End,
        ];
        let items = compile(commands.clone());
        assert_eq!(items.len(), 1 + 1 + 5 + 7);
        assert_eq!(items[0], ListItem::Call(Command::Enable(7)));
        let ListItem::Vertices(run) = &items[1] else { panic!("a run") };
        assert_eq!(run.mode, 4);
        assert_eq!(run.positions.len(), 4);
        // Vertex 0 has no normal before it in the run; 1 and 2 take +z, 3 takes −z.
        assert_eq!(run.first_with_normal, 1);
        assert_eq!(run.normals, vec![Vec3::Z, Vec3::Z, -Vec3::Z]);
        assert_eq!(run.last_normal, Some(Vec3::new(0.0, 0.0, 0.5)));
        let rest: Vec<ListItem> = commands[10..].iter().cloned().map(ListItem::Call).collect();
        assert_eq!(&items[2..], &rest[..]);
    }
}
