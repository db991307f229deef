//! Display lists (§5.4): named, immutable sequences of commands.

use std::collections::HashMap;
use std::sync::Arc;

use glimmer_state::{GlError, GlResult};

use crate::command::Command;
use crate::vertex_run::{ListItem, compile};

/// GL_MAX_LIST_NESTING (the spec requires ≥ 64).
pub const MAX_LIST_NESTING: u32 = 64;

#[derive(Default)]
pub struct DisplayLists {
    /// Compiled lists: commands, with Begin/Normal/Vertex/End runs as vertex arrays.
    lists: HashMap<u32, Arc<[ListItem]>>,
    /// Names handed out by glGenLists but not (yet) defined.
    reserved: std::collections::HashSet<u32>,
    compiling: Option<Compiling>,
    pub base: u32,
    pub nesting: u32,
}

struct Compiling {
    name: u32,
    execute: bool,
    commands: Vec<Command>,
}

impl DisplayLists {
    pub fn is_compiling(&self) -> bool {
        self.compiling.is_some()
    }

    pub fn executes_while_compiling(&self) -> bool {
        self.compiling.as_ref().is_some_and(|c| c.execute)
    }

    /// GL_LIST_INDEX and GL_LIST_MODE.
    pub fn compiling_name(&self) -> u32 {
        self.compiling.as_ref().map_or(0, |c| c.name)
    }

    pub fn compiling_mode(&self) -> u32 {
        use glimmer_state::gl;
        match &self.compiling {
            Some(c) if c.execute => gl::COMPILE_AND_EXECUTE,
            _ => gl::COMPILE,
        }
    }

    pub fn record(&mut self, cmd: Command) {
        if let Some(c) = &mut self.compiling {
            c.commands.push(cmd);
        }
    }

    /// glGenLists: `range` consecutive unused names; 0 if there are not that many.
    pub fn generate(&mut self, range: i32) -> GlResult<u32> {
        if range < 0 {
            return Err(GlError::InvalidValue);
        }
        if range == 0 {
            return Ok(0);
        }
        // The first run of `range` consecutive unused names, scanning up from 1.
        let range = range as u32;
        let (mut first, mut free) = (1u32, 0u32);
        let mut name = 1u32;
        while free < range {
            if self.is_list(name) {
                (first, free) = (name.wrapping_add(1), 0);
            } else {
                free += 1;
            }
            if free < range {
                let Some(next) = name.checked_add(1) else { return Ok(0) };
                name = next;
            }
        }
        self.reserved.extend(first..=name);
        Ok(first)
    }

    pub fn is_list(&self, name: u32) -> bool {
        self.lists.contains_key(&name) || self.reserved.contains(&name)
    }

    /// glNewList.
    pub fn begin(&mut self, name: u32, execute: bool) -> GlResult {
        if name == 0 {
            return Err(GlError::InvalidValue);
        }
        if self.compiling.is_some() {
            return Err(GlError::InvalidOperation);
        }
        self.compiling = Some(Compiling { name, execute, commands: Vec::new() });
        Ok(())
    }

    /// glEndList: the list replaces any earlier list of that name.
    pub fn end(&mut self) -> GlResult {
        let c = self.compiling.take().ok_or(GlError::InvalidOperation)?;
        self.reserved.remove(&c.name);
        self.lists.insert(c.name, compile(c.commands).into());
        Ok(())
    }

    pub fn get(&self, name: u32) -> Option<Arc<[ListItem]>> {
        self.lists.get(&name).cloned()
    }

    /// glDeleteLists.
    pub fn delete(&mut self, first: u32, range: i32) -> GlResult {
        if range < 0 {
            return Err(GlError::InvalidValue);
        }
        for i in 0..range as u32 {
            let Some(name) = first.checked_add(i) else { break };
            self.lists.remove(&name);
            self.reserved.remove(&name);
        }
        Ok(())
    }
}
