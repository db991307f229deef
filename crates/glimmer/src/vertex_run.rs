//! Display lists store each glBegin … glEnd made only of glNormal and glVertex calls as one
//! [`VertexRun`]: the positions and normals as arrays, appended to the vertex batch in bulk
//! when the list is called, instead of one stored command (and one dispatch) per call.
//!
//! Replaying a run has exactly the effects of replaying its calls: Begin and End run as
//! commands (with their errors, e.g. a Begin inside Begin/End); each vertex takes the normal of
//! the last glNormal before it in the run, or the current normal at call time if none came
//! before it; the current colour and edge flag (no call in a run changes them); the current
//! normal ends as the run's last glNormal; and the pending-attribute flags of
//! `material_flush` are set as the calls set them (they are plain flags, so once is the same).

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
    Some((run, end + 1))
}

impl Context {
    /// glCallList's replay of one run: what its Begin, Normal, Vertex and End calls would do.
    pub(crate) fn replay_vertex_run(&mut self, run: &VertexRun) {
        let _ = self.execute_recording_error(Command::Begin(run.mode));
        if run.last_normal.is_some() {
            self.material_flush.attrib_given(false);
        }
        // A vertex outside Begin/End (here: after a failed Begin) does nothing.
        if self.begin_mode.is_some() {
            self.material_flush.vertex_given();
            let c = self.state.current;
            let b = &mut self.batch;
            let n = run.positions.len();
            b.object.extend_from_slice(&run.positions);
            b.normals.extend(std::iter::repeat_n(c.normal, run.first_with_normal));
            b.normals.extend_from_slice(&run.normals);
            b.colors.extend(std::iter::repeat_n(c.color, n));
            b.edge_flags.extend(std::iter::repeat_n(c.edge_flag, n));
        }
        if let Some(n) = run.last_normal {
            self.state.current.normal = n;
        }
        let _ = self.execute_recording_error(Command::End);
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
