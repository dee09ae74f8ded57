//! Occlusion queries (GL 1.5 §4.1.6.1, ARB_occlusion_query) with Mesa's errors
//! (main/queryobj.c; docs/mesa-findings.md "Occlusion queries"): per-context query names,
//! GL_SAMPLES_PASSED counted by the fragment pipeline (`raster::SampleCounter`: every fragment
//! that passes the per-fragment tests; the fast kernels are not used while a query is active).

use std::collections::BTreeMap;

use raster::SampleCounter;

use crate::api::list::record;
use crate::context::Context;
use crate::enums::*;
use crate::types::*;

/// One query object: its last result, and whether it was ever begun (glIsQuery).
#[derive(Clone, Copy, Debug, Default)]
struct QueryObject {
    result: u64,
    ever_bound: bool,
}

/// The context's query objects and the active GL_SAMPLES_PASSED query.
#[derive(Debug, Default)]
pub(crate) struct Queries {
    objects: BTreeMap<GLuint, QueryObject>,
    max_key: GLuint,
    active: Option<(GLuint, SampleCounter)>,
}

impl Queries {
    /// The counter draws add their passing fragments to, while a query is active.
    pub(crate) fn counter(&self) -> Option<SampleCounter> {
        self.active.as_ref().map(|(_, c)| c.clone())
    }
}

impl Context {
    /// Every queued primitive drawn and the worker threads finished (the counter is final).
    fn finish_counting(&mut self) {
        self.flush_current();
        self.flush_vertices();
        self.flush_bitmaps();
        self.join_raster();
    }

    /// glGenQueries.
    pub fn gen_queries(&mut self, n: GLsizei, ids: &mut [GLuint]) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        if n < 0 || ids.len() < n as usize {
            return self.set_error(GL_INVALID_VALUE);
        }
        let q = &mut self.queries;
        if (u32::MAX - q.max_key) < n as u32 {
            return self.set_error(GL_OUT_OF_MEMORY);
        }
        for out in ids.iter_mut().take(n as usize) {
            q.max_key += 1;
            q.objects.insert(q.max_key, QueryObject::default());
            *out = q.max_key;
        }
    }

    /// glDeleteQueries: deleting the active query ends it (its result is dropped).
    pub fn delete_queries(&mut self, n: GLsizei, ids: &[GLuint]) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        if n < 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        for &id in ids.iter().take(n as usize) {
            if self.queries.active.as_ref().is_some_and(|a| a.0 == id) {
                self.finish_counting();
                self.queries.active = None;
            }
            self.queries.objects.remove(&id);
        }
    }

    /// glIsQuery: a name that was begun at least once.
    pub fn is_query(&mut self, id: GLuint) -> bool {
        if self.inside_begin_end_else_flush() {
            return false;
        }
        self.queries.objects.get(&id).is_some_and(|q| q.ever_bound)
    }

    /// glBeginQuery(GL_SAMPLES_PASSED, id): a name never generated is created (Mesa's
    /// compatibility profile); id 0 or a query already active is GL_INVALID_OPERATION.
    pub fn begin_query(&mut self, target: GLenum, id: GLuint) {
        record!(self, move |c: &mut Context| c.begin_query(target, id));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if target != GL_SAMPLES_PASSED {
            return self.set_error(GL_INVALID_ENUM);
        }
        if id == 0 || self.queries.active.is_some() {
            return self.set_error(GL_INVALID_OPERATION);
        }
        // Earlier primitives are drawn without the counter.
        self.finish_counting();
        let q = &mut self.queries;
        q.max_key = q.max_key.max(id);
        q.objects.entry(id).or_default().ever_bound = true;
        q.active = Some((id, SampleCounter::default()));
    }

    /// glEndQuery: every primitive drawn since glBeginQuery is counted into the result.
    pub fn end_query(&mut self, target: GLenum) {
        record!(self, move |c: &mut Context| c.end_query(target));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if target != GL_SAMPLES_PASSED {
            return self.set_error(GL_INVALID_ENUM);
        }
        if self.queries.active.is_none() {
            return self.set_error(GL_INVALID_OPERATION);
        }
        self.finish_counting();
        if let Some((id, counter)) = self.queries.active.take() {
            if let Some(o) = self.queries.objects.get_mut(&id) {
                o.result = counter.get();
            }
        }
    }

    /// glGetQueryiv: None (nothing written) with an error.
    pub fn get_query(&mut self, target: GLenum, pname: GLenum) -> Option<GLint> {
        if self.inside_begin_end_else_flush() {
            return None;
        }
        if target != GL_SAMPLES_PASSED {
            self.set_error(GL_INVALID_ENUM);
            return None;
        }
        match pname {
            GL_CURRENT_QUERY => Some(self.queries.active.as_ref().map_or(0, |a| a.0) as GLint),
            GL_QUERY_COUNTER_BITS => Some(64),
            _ => {
                self.set_error(GL_INVALID_ENUM);
                None
            }
        }
    }

    /// glGetQueryObject[u]iv: the result or its availability; an unknown, never begun or
    /// active query is GL_INVALID_OPERATION, then a bad pname GL_INVALID_ENUM. The result is
    /// always available here (fixedgl counts when the query ends; llvmpipe may answer
    /// GL_QUERY_RESULT_AVAILABLE with false until it has finished drawing).
    pub fn get_query_object(&mut self, id: GLuint, pname: GLenum) -> Option<u64> {
        if self.inside_begin_end_else_flush() {
            return None;
        }
        let active = self.queries.active.as_ref().is_some_and(|a| a.0 == id);
        let Some(q) = self
            .queries
            .objects
            .get(&id)
            .filter(|q| q.ever_bound && !active)
        else {
            self.set_error(GL_INVALID_OPERATION);
            return None;
        };
        match pname {
            GL_QUERY_RESULT => Some(q.result),
            GL_QUERY_RESULT_AVAILABLE => Some(1),
            _ => {
                self.set_error(GL_INVALID_ENUM);
                None
            }
        }
    }
}
