//! Evaluators (GL 2.1 §5.1) as Mesa 22.3.6 has them (main/eval.c, vbo/vbo_exec_eval.c,
//! main/draw.c's glEvalMesh, dlist.c's compiled glMap; docs/mesa-findings.md "Evaluators"):
//!
//! * glMap1/glMap2 copy their control points (converted to f32) and store `1 / (u2 − u1)`; the
//!   domain maps u to `(u − u1) · du` before the Bézier evaluation (`tnl::bezier`).
//! * glEvalCoord evaluates the enabled maps — the highest-dimension vertex and texture maps,
//!   colour and normal; index maps are stored only — and issues the vertex as glVertex3/4 would
//!   with the evaluated attributes, which apply to that vertex alone. GL_AUTO_NORMAL takes the
//!   surface point from de Casteljau with the normalized cross product of its directions.
//! * glEvalMesh steps u by the grid's stored `(u2 − u1) / n` (0 until glMapGrid is called),
//!   glEvalPoint computes `i · du + u1` afresh.
//! * Compiled glMap copies the points with the caller's stride and replays them packed; an
//!   invalid target compiles no points, so the replay fails with GL_INVALID_VALUE.

use glam::{Vec3, Vec4};

use crate::api::list::record;
use crate::context::Context;
use crate::enums::*;
use crate::tnl::bezier::{self, Net, MAX_EVAL_ORDER};
use crate::types::*;

/// Components per control point of the nine targets, in the order GL_MAPn_COLOR_4 …
/// GL_MAPn_VERTEX_4 (table 5.1).
const COMPONENTS: [usize; 9] = [4, 1, 3, 1, 2, 3, 4, 3, 4];
const COLOR: usize = 0;
const NORMAL: usize = 2;
const TEX1: usize = 3;
const VERTEX3: usize = 7;

/// The target's index among the nine of its dimension and the dimension (1 or 2).
fn target_slot(target: GLenum) -> Option<(usize, u8)> {
    match target {
        GL_MAP1_COLOR_4..=GL_MAP1_VERTEX_4 => Some(((target - GL_MAP1_COLOR_4) as usize, 1)),
        GL_MAP2_COLOR_4..=GL_MAP2_VERTEX_4 => Some(((target - GL_MAP2_COLOR_4) as usize, 2)),
        _ => None,
    }
}

/// True for the evaluator capabilities (the map enables and GL_AUTO_NORMAL).
pub(crate) fn is_eval_cap(cap: GLenum) -> bool {
    cap == GL_AUTO_NORMAL || target_slot(cap).is_some()
}

/// One map: its orders, domain and `1 / (u2 − u1)` (0 for the initial maps, as Mesa never
/// sets it there), and the control points followed by Mesa's scratch space.
#[derive(Clone, Debug)]
struct Map {
    uorder: usize,
    vorder: usize,
    u: [f32; 2],
    v: [f32; 2],
    du: f32,
    dv: f32,
    points: Vec<f32>,
}

impl Map {
    fn initial(slot: usize, two: bool) -> Map {
        let init: [f32; 4] = match slot {
            COLOR => [1.0; 4],
            1 => [1.0, 0.0, 0.0, 0.0],
            NORMAL => [0.0, 0.0, 1.0, 0.0],
            _ => [0.0, 0.0, 0.0, 1.0],
        };
        Map {
            uorder: 1,
            vorder: if two { 1 } else { 0 },
            u: [0.0, 1.0],
            v: [0.0, 1.0],
            du: 0.0,
            dv: 0.0,
            points: init[..COMPONENTS[slot]].to_vec(),
        }
    }
}

/// The grids of glMapGrid (part of GL_EVAL_BIT).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Grids {
    un1: GLint,
    u1: [f32; 2],
    du1: f32,
    un2: GLint,
    u2: [f32; 2],
    du2: f32,
    vn2: GLint,
    v2: [f32; 2],
    dv2: f32,
}

impl Default for Grids {
    fn default() -> Self {
        Grids {
            un1: 1,
            u1: [0.0, 1.0],
            du1: 0.0,
            un2: 1,
            u2: [0.0, 1.0],
            du2: 0.0,
            vn2: 1,
            v2: [0.0, 1.0],
            dv2: 0.0,
        }
    }
}

/// The evaluator state: the maps and grids (enables live with the other capabilities).
#[derive(Clone, Debug)]
pub(crate) struct EvalState {
    map1: Vec<Map>,
    map2: Vec<Map>,
    pub grids: Grids,
}

impl Default for EvalState {
    fn default() -> Self {
        EvalState {
            map1: (0..9).map(|s| Map::initial(s, false)).collect(),
            map2: (0..9).map(|s| Map::initial(s, true)).collect(),
            grids: Grids::default(),
        }
    }
}

/// Control points as given to glMap: f32 or f64 values, `None` for a NULL pointer.
#[derive(Clone, Copy)]
enum Points<'a> {
    F(&'a [f32]),
    D(&'a [f64]),
}

impl Points<'_> {
    fn get(&self, i: usize) -> f32 {
        match self {
            Points::F(p) => p.get(i).copied().unwrap_or(0.0),
            Points::D(p) => p.get(i).map_or(0.0, |&d| d as f32),
        }
    }
}

/// eval.c's _mesa_copy_map_points2f (a curve is a surface of one row): `uorder × vorder`
/// points of `k` components, `ustride`/`vstride` values apart.
fn copy_points(
    p: Points<'_>,
    k: usize,
    uorder: usize,
    ustride: usize,
    vorder: usize,
    vstride: usize,
) -> Vec<f32> {
    let mut out = Vec::with_capacity(uorder * vorder * k);
    for i in 0..uorder {
        for j in 0..vorder {
            let at = i * ustride + j * vstride;
            out.extend((0..k).map(|c| p.get(at + c)));
        }
    }
    out
}

/// C's lroundf stored into a GLint (the long truncated to 32 bits), as glGetMapiv rounds.
fn lround_int(v: f32) -> GLint {
    let r = v.round();
    if r.is_nan() || r.abs() >= 9.223_372e18 {
        i64::MIN as GLint
    } else {
        r as i64 as GLint
    }
}

impl Context {
    /// The enable of an evaluator capability.
    fn eval_enabled(&self, cap: GLenum) -> bool {
        self.other_caps.contains(&cap)
    }

    /// The vertex map of dimension `dim` in use (GL_MAPn_VERTEX_4 before _3) and its size.
    fn vertex_map(&self, two: bool) -> Option<(usize, usize)> {
        let base = if two {
            GL_MAP2_COLOR_4
        } else {
            GL_MAP1_COLOR_4
        };
        if self.eval_enabled(base + 8) {
            Some((8, 4))
        } else if self.eval_enabled(base + VERTEX3 as GLenum) {
            Some((VERTEX3, 3))
        } else {
            None
        }
    }

    /// The texture-coordinate map in use (the highest dimension enabled) and its size.
    fn tex_map(&self, two: bool) -> Option<(usize, usize)> {
        let base = if two {
            GL_MAP2_COLOR_4
        } else {
            GL_MAP1_COLOR_4
        };
        (0..4)
            .rev()
            .map(|d| TEX1 + d)
            .find(|&s| self.eval_enabled(base + s as GLenum))
            .map(|s| (s, COMPONENTS[s]))
    }

    #[allow(clippy::too_many_arguments)]
    fn map_common(
        &mut self,
        target: GLenum,
        u: [f32; 2],
        ustride: GLint,
        uorder: GLint,
        v: Option<([f32; 2], GLint, GLint)>,
        points: Option<Points<'_>>,
    ) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        let two = v.is_some();
        if u[0] == u[1] {
            return self.set_error(GL_INVALID_VALUE);
        }
        if let Some((v, _, _)) = v {
            if v[0] == v[1] {
                return self.set_error(GL_INVALID_VALUE);
            }
        }
        let max = MAX_EVAL_ORDER as GLint;
        if !(1..=max).contains(&uorder) {
            return self.set_error(GL_INVALID_VALUE);
        }
        if let Some((_, _, vorder)) = v {
            if !(1..=max).contains(&vorder) {
                return self.set_error(GL_INVALID_VALUE);
            }
        }
        // glMap2 does not check for NULL (eval.c): the map takes the orders and domain and no
        // points (glGetMap GL_COEFF then writes nothing; Mesa would crash evaluating it).
        if points.is_none() && !two {
            return self.set_error(GL_INVALID_VALUE);
        }
        let slot = match target_slot(target) {
            Some((s, d)) if (d == 2) == two => s,
            _ => return self.set_error(GL_INVALID_ENUM),
        };
        let k = COMPONENTS[slot];
        if ustride < k as GLint {
            return self.set_error(GL_INVALID_VALUE);
        }
        if let Some((_, vstride, _)) = v {
            if vstride < k as GLint {
                return self.set_error(GL_INVALID_VALUE);
            }
        }
        let uorder = uorder as usize;
        let map = match v {
            None => Map {
                uorder,
                vorder: 0,
                u,
                v: [0.0, 1.0],
                du: 1.0 / (u[1] - u[0]),
                dv: 0.0,
                points: points.map_or_else(Vec::new, |p| {
                    copy_points(p, k, uorder, ustride as usize, 1, 0)
                }),
            },
            Some((v, vstride, vorder)) => {
                let vorder = vorder as usize;
                let (us, vs) = (ustride as usize, vstride as usize);
                let pts = points.map_or_else(Vec::new, |p| {
                    let mut pts = copy_points(p, k, uorder, us, vorder, vs);
                    pts.resize(bezier::surface_storage(k, uorder, vorder), 0.0);
                    pts
                });
                Map {
                    uorder,
                    vorder,
                    u,
                    v,
                    du: 1.0 / (u[1] - u[0]),
                    dv: 1.0 / (v[1] - v[0]),
                    points: pts,
                }
            }
        };
        if two {
            self.eval.map2[slot] = map;
        } else {
            self.eval.map1[slot] = map;
        }
    }

    /// Records a glMap as dlist.c compiles it: the points copied now with the caller's
    /// strides (none for an invalid target or a NULL pointer), replayed packed.
    #[allow(clippy::too_many_arguments)]
    fn record_map(
        &mut self,
        target: GLenum,
        u: [f32; 2],
        ustride: GLint,
        uorder: GLint,
        v: Option<([f32; 2], GLint, GLint)>,
        points: Option<Points<'_>>,
    ) -> bool {
        let k = target_slot(target).map_or(0, |(s, _)| COMPONENTS[s]);
        let copy = points.filter(|_| k > 0).map(|p| {
            let (vstride, vorder) = v.map_or((0, 1), |(_, s, o)| (s, o));
            let n = |x: GLint| x.max(0) as usize;
            copy_points(p, k, n(uorder), n(ustride), n(vorder), n(vstride))
        });
        let kk = k as GLint;
        let cmd = move |c: &mut Context| {
            let p = copy.as_deref().map(Points::F);
            let v = v.map(|(v, _, vorder)| (v, kk, vorder));
            let ustride = if v.is_some() {
                kk * v.map_or(0, |x| x.2)
            } else {
                kk
            };
            c.map_common(target, u, ustride, uorder, v, p);
        };
        self.lists.record_cold(cmd)
    }

    /// glMap1f (`None` for a NULL `points`): `points` holds the control points `stride`
    /// values apart.
    pub fn map_1f(
        &mut self,
        target: GLenum,
        u1: GLfloat,
        u2: GLfloat,
        stride: GLint,
        order: GLint,
        points: Option<&[GLfloat]>,
    ) {
        let p = points.map(Points::F);
        if self.lists.recording() && self.record_map(target, [u1, u2], stride, order, None, p) {
            return;
        }
        self.map_common(target, [u1, u2], stride, order, None, p)
    }

    /// glMap1d (the domain and points converted to f32).
    pub fn map_1d(
        &mut self,
        target: GLenum,
        u1: GLdouble,
        u2: GLdouble,
        stride: GLint,
        order: GLint,
        points: Option<&[GLdouble]>,
    ) {
        let p = points.map(Points::D);
        let u = [u1 as f32, u2 as f32];
        if self.lists.recording() && self.record_map(target, u, stride, order, None, p) {
            return;
        }
        self.map_common(target, u, stride, order, None, p)
    }

    /// glMap2f: control point (i, j) at `i · ustride + j · vstride`.
    #[allow(clippy::too_many_arguments)]
    pub fn map_2f(
        &mut self,
        target: GLenum,
        u1: GLfloat,
        u2: GLfloat,
        ustride: GLint,
        uorder: GLint,
        v1: GLfloat,
        v2: GLfloat,
        vstride: GLint,
        vorder: GLint,
        points: Option<&[GLfloat]>,
    ) {
        let p = points.map(Points::F);
        let v = Some(([v1, v2], vstride, vorder));
        if self.lists.recording() && self.record_map(target, [u1, u2], ustride, uorder, v, p) {
            return;
        }
        self.map_common(target, [u1, u2], ustride, uorder, v, p)
    }

    /// glMap2d.
    #[allow(clippy::too_many_arguments)]
    pub fn map_2d(
        &mut self,
        target: GLenum,
        u1: GLdouble,
        u2: GLdouble,
        ustride: GLint,
        uorder: GLint,
        v1: GLdouble,
        v2: GLdouble,
        vstride: GLint,
        vorder: GLint,
        points: Option<&[GLdouble]>,
    ) {
        let p = points.map(Points::D);
        let u = [u1 as f32, u2 as f32];
        let v = Some(([v1 as f32, v2 as f32], vstride, vorder));
        if self.lists.recording() && self.record_map(target, u, ustride, uorder, v, p) {
            return;
        }
        self.map_common(target, u, ustride, uorder, v, p)
    }

    /// The number of values glGetMap writes for `target` and `query`, or None (with
    /// GL_INVALID_ENUM recorded) for a bad pair.
    fn get_map(&mut self, target: GLenum, query: GLenum) -> Option<(Vec<f32>, bool)> {
        let Some((slot, dim)) = target_slot(target) else {
            self.set_error(GL_INVALID_ENUM);
            return None;
        };
        let m = if dim == 1 {
            &self.eval.map1[slot]
        } else {
            &self.eval.map2[slot]
        };
        let two = dim == 2;
        let n = COMPONENTS[slot] * m.uorder * if two { m.vorder } else { 1 };
        Some(match query {
            GL_COEFF => (m.points.get(..n).unwrap_or_default().to_vec(), true),
            GL_ORDER if two => (vec![m.uorder as f32, m.vorder as f32], false),
            GL_ORDER => (vec![m.uorder as f32], false),
            GL_DOMAIN if two => (vec![m.u[0], m.u[1], m.v[0], m.v[1]], true),
            GL_DOMAIN => (vec![m.u[0], m.u[1]], true),
            _ => {
                self.set_error(GL_INVALID_ENUM);
                return None;
            }
        })
    }

    /// glGetMapfv: the values to write (None: nothing written).
    pub fn get_map_fv(&mut self, target: GLenum, query: GLenum) -> Option<Vec<GLfloat>> {
        self.get_map(target, query).map(|(v, _)| v)
    }

    /// glGetMapdv.
    pub fn get_map_dv(&mut self, target: GLenum, query: GLenum) -> Option<Vec<GLdouble>> {
        self.get_map(target, query)
            .map(|(v, _)| v.iter().map(|&x| x as f64).collect())
    }

    /// glGetMapiv: coefficients and domains rounded as lroundf, orders exact.
    pub fn get_map_iv(&mut self, target: GLenum, query: GLenum) -> Option<Vec<GLint>> {
        self.get_map(target, query).map(|(v, round)| {
            v.iter()
                .map(|&x| if round { lround_int(x) } else { x as GLint })
                .collect()
        })
    }

    /// glMapGrid1f.
    pub fn map_grid_1f(&mut self, un: GLint, u1: GLfloat, u2: GLfloat) {
        record!(self, move |c: &mut Context| c.map_grid_1f(un, u1, u2));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if un < 1 {
            return self.set_error(GL_INVALID_VALUE);
        }
        let g = &mut self.eval.grids;
        g.un1 = un;
        g.u1 = [u1, u2];
        g.du1 = (u2 - u1) / un as f32;
    }

    /// glMapGrid1d.
    pub fn map_grid_1d(&mut self, un: GLint, u1: GLdouble, u2: GLdouble) {
        self.map_grid_1f(un, u1 as f32, u2 as f32)
    }

    /// glMapGrid2f.
    pub fn map_grid_2f(
        &mut self,
        un: GLint,
        u1: GLfloat,
        u2: GLfloat,
        vn: GLint,
        v1: GLfloat,
        v2: GLfloat,
    ) {
        record!(self, move |c: &mut Context| c
            .map_grid_2f(un, u1, u2, vn, v1, v2));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if un < 1 || vn < 1 {
            return self.set_error(GL_INVALID_VALUE);
        }
        let g = &mut self.eval.grids;
        g.un2 = un;
        g.u2 = [u1, u2];
        g.du2 = (u2 - u1) / un as f32;
        g.vn2 = vn;
        g.v2 = [v1, v2];
        g.dv2 = (v2 - v1) / vn as f32;
    }

    /// glMapGrid2d.
    pub fn map_grid_2d(
        &mut self,
        un: GLint,
        u1: GLdouble,
        u2: GLdouble,
        vn: GLint,
        v1: GLdouble,
        v2: GLdouble,
    ) {
        self.map_grid_2f(un, u1 as f32, u2 as f32, vn, v1 as f32, v2 as f32)
    }

    /// (GL_MAP1_GRID_DOMAIN, GL_MAP1_GRID_SEGMENTS, GL_MAP2_GRID_DOMAIN,
    /// GL_MAP2_GRID_SEGMENTS) for glGet.
    pub(crate) fn eval_grid_state(&self) -> ([f32; 2], GLint, [f32; 4], [GLint; 2]) {
        let g = &self.eval.grids;
        (
            g.u1,
            g.un1,
            [g.u2[0], g.u2[1], g.v2[0], g.v2[1]],
            [g.un2, g.vn2],
        )
    }

    /// Issues the evaluated vertex with the evaluated attributes, which apply to it alone
    /// (the current values are restored after it, as vbo_exec's _mesa_EvalCoord does).
    fn emit_evaluated(
        &mut self,
        position: Vec4,
        color: Option<Vec4>,
        normal: Option<Vec3>,
        tex: Option<Vec4>,
    ) {
        let saved = self.current;
        if let Some(c) = color {
            self.set_current_color(c);
        }
        if let Some(n) = normal {
            self.current.normal = n;
        }
        if let Some(t) = tex {
            self.set_current_tex_coord(t);
        }
        // Through glVertex itself: while a GL_COMPILE_AND_EXECUTE list is compiled Mesa's
        // evaluator issues its vertex through the list's dispatch, which compiles it too.
        self.vertex_4f(position.x, position.y, position.z, position.w);
        if color.is_some() {
            self.set_current_color(saved.color);
        }
        self.current.normal = saved.normal;
        if tex.is_some() {
            self.set_current_tex_coord(saved.tex_coord[0]);
        }
    }

    /// Evaluates map `slot` of dimension 1 at u into `(0, 0, 0, 1)`.
    fn eval1(&self, slot: usize, u: f32) -> Vec4 {
        let m = &self.eval.map1[slot];
        let uu = (u - m.u[0]) * m.du;
        let mut out = [0.0, 0.0, 0.0, 1.0];
        bezier::horner_curve(&m.points, &mut out, uu, COMPONENTS[slot], m.uorder);
        Vec4::from_array(out)
    }

    /// Evaluates map `slot` of dimension 2 at (u, v) into `(0, 0, 0, 1)`.
    fn eval2(&mut self, slot: usize, u: f32, v: f32) -> Vec4 {
        let m = &mut self.eval.map2[slot];
        let uu = (u - m.u[0]) * m.du;
        let vv = (v - m.v[0]) * m.dv;
        let mut out = [0.0, 0.0, 0.0, 1.0];
        let (k, uo, vo) = (COMPONENTS[slot], m.uorder, m.vorder);
        bezier::horner_surface(&mut Net(&mut m.points), &mut out, uu, vv, k, uo, vo);
        Vec4::from_array(out)
    }

    /// glEvalCoord1f (GL 2.1 §5.1; vbo_exec_do_EvalCoord1f).
    pub fn eval_coord_1f(&mut self, u: GLfloat) {
        record!(self, move |c: &mut Context| c.eval_coord_1f(u));
        let color = self
            .eval_enabled(GL_MAP1_COLOR_4)
            .then(|| self.eval1(COLOR, u));
        let normal = self
            .eval_enabled(GL_MAP1_NORMAL)
            .then(|| self.eval1(NORMAL, u).truncate());
        let tex = self.tex_map(false).map(|(s, _)| self.eval1(s, u));
        let Some((slot, size)) = self.vertex_map(false) else {
            return;
        };
        let mut p = self.eval1(slot, u);
        if size == 3 {
            p.w = 1.0;
        }
        self.emit_evaluated(p, color, normal, tex);
    }

    /// glEvalCoord2f (vbo_exec_do_EvalCoord2f), with GL_AUTO_NORMAL.
    pub fn eval_coord_2f(&mut self, u: GLfloat, v: GLfloat) {
        record!(self, move |c: &mut Context| c.eval_coord_2f(u, v));
        let color = self
            .eval_enabled(GL_MAP2_COLOR_4)
            .then(|| self.eval2(COLOR, u, v));
        let mut normal = self
            .eval_enabled(GL_MAP2_NORMAL)
            .then(|| self.eval2(NORMAL, u, v).truncate());
        let tex = self.tex_map(true).map(|(s, _)| self.eval2(s, u, v));
        let Some((slot, size)) = self.vertex_map(true) else {
            return;
        };
        let p = if self.eval_enabled(GL_AUTO_NORMAL) {
            let m = &mut self.eval.map2[slot];
            let uu = (u - m.u[0]) * m.du;
            let vv = (v - m.v[0]) * m.dv;
            let (mut p, mut du, mut dv) = ([0.0, 0.0, 0.0, 1.0], [0.0f32; 4], [0.0f32; 4]);
            let (uo, vo) = (m.uorder, m.vorder);
            let net = &mut Net(&mut m.points);
            bezier::de_casteljau_surface(net, &mut p, &mut du, &mut dv, uu, vv, size, uo, vo);
            if size == 4 {
                for k in 0..3 {
                    du[k] = du[k] * p[3] - du[3] * p[k];
                    dv[k] = dv[k] * p[3] - dv[3] * p[k];
                }
            }
            let mut n = [
                du[1] * dv[2] - du[2] * dv[1],
                du[2] * dv[0] - du[0] * dv[2],
                du[0] * dv[1] - du[1] * dv[0],
            ];
            let len = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
            if len != 0.0 {
                let inv = 1.0 / len.sqrt();
                n.iter_mut().for_each(|c| *c *= inv);
            }
            normal = Some(Vec3::from_array(n));
            Vec4::from_array(p)
        } else {
            self.eval2(slot, u, v)
        };
        let p = if size == 3 { p.with_w(1.0) } else { p };
        self.emit_evaluated(p, color, normal, tex);
    }

    /// glEvalCoord1d.
    pub fn eval_coord_1d(&mut self, u: GLdouble) {
        self.eval_coord_1f(u as f32)
    }
    /// glEvalCoord1fv.
    pub fn eval_coord_1fv(&mut self, u: &[GLfloat; 1]) {
        self.eval_coord_1f(u[0])
    }
    /// glEvalCoord1dv.
    pub fn eval_coord_1dv(&mut self, u: &[GLdouble; 1]) {
        self.eval_coord_1f(u[0] as f32)
    }
    /// glEvalCoord2d.
    pub fn eval_coord_2d(&mut self, u: GLdouble, v: GLdouble) {
        self.eval_coord_2f(u as f32, v as f32)
    }
    /// glEvalCoord2fv.
    pub fn eval_coord_2fv(&mut self, u: &[GLfloat; 2]) {
        self.eval_coord_2f(u[0], u[1])
    }
    /// glEvalCoord2dv.
    pub fn eval_coord_2dv(&mut self, u: &[GLdouble; 2]) {
        self.eval_coord_2f(u[0] as f32, u[1] as f32)
    }

    /// glEvalPoint1: u = i · ((u2 − u1) / n) + u1.
    pub fn eval_point_1(&mut self, i: GLint) {
        record!(self, move |c: &mut Context| c.eval_point_1(i));
        let g = self.eval.grids;
        let du = (g.u1[1] - g.u1[0]) / g.un1 as f32;
        self.eval_coord_1f(i as f32 * du + g.u1[0]);
    }

    /// glEvalPoint2.
    pub fn eval_point_2(&mut self, i: GLint, j: GLint) {
        record!(self, move |c: &mut Context| c.eval_point_2(i, j));
        let g = self.eval.grids;
        let du = (g.u2[1] - g.u2[0]) / g.un2 as f32;
        let dv = (g.v2[1] - g.v2[0]) / g.vn2 as f32;
        self.eval_coord_2f(i as f32 * du + g.u2[0], j as f32 * dv + g.v2[0]);
    }

    /// glEvalMesh1 (draw.c): GL_POINT or GL_LINE; nothing without a vertex map.
    pub fn eval_mesh_1(&mut self, mode: GLenum, i1: GLint, i2: GLint) {
        record!(self, move |c: &mut Context| c.eval_mesh_1(mode, i1, i2));
        if self.inside_begin_end_else_flush() {
            return;
        }
        let prim = match mode {
            GL_POINT => GL_POINTS,
            GL_LINE => GL_LINE_STRIP,
            _ => return self.set_error(GL_INVALID_ENUM),
        };
        if self.vertex_map(false).is_none() {
            return;
        }
        let du = self.eval.grids.du1;
        let mut u = self.eval.grids.u1[0] + i1 as f32 * du;
        self.begin(prim);
        for _ in i1..=i2 {
            self.eval_coord_1f(u);
            u += du;
        }
        self.end();
    }

    /// glEvalMesh2 (draw.c): points, rows then columns of line strips, or triangle strips.
    pub fn eval_mesh_2(&mut self, mode: GLenum, i1: GLint, i2: GLint, j1: GLint, j2: GLint) {
        record!(self, move |c: &mut Context| c
            .eval_mesh_2(mode, i1, i2, j1, j2));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if !matches!(mode, GL_POINT | GL_LINE | GL_FILL) {
            return self.set_error(GL_INVALID_ENUM);
        }
        if self.vertex_map(true).is_none() {
            return;
        }
        let g = self.eval.grids;
        let (du, dv) = (g.du2, g.dv2);
        let v1 = g.v2[0] + j1 as f32 * dv;
        let u1 = g.u2[0] + i1 as f32 * du;
        match mode {
            GL_POINT => {
                self.begin(GL_POINTS);
                let mut v = v1;
                for _ in j1..=j2 {
                    let mut u = u1;
                    for _ in i1..=i2 {
                        self.eval_coord_2f(u, v);
                        u += du;
                    }
                    v += dv;
                }
                self.end();
            }
            GL_LINE => {
                let mut v = v1;
                for _ in j1..=j2 {
                    self.begin(GL_LINE_STRIP);
                    let mut u = u1;
                    for _ in i1..=i2 {
                        self.eval_coord_2f(u, v);
                        u += du;
                    }
                    self.end();
                    v += dv;
                }
                let mut u = u1;
                for _ in i1..=i2 {
                    self.begin(GL_LINE_STRIP);
                    let mut v = v1;
                    for _ in j1..=j2 {
                        self.eval_coord_2f(u, v);
                        v += dv;
                    }
                    self.end();
                    u += du;
                }
            }
            _ => {
                let mut v = v1;
                for _ in j1..j2 {
                    self.begin(GL_TRIANGLE_STRIP);
                    let mut u = u1;
                    for _ in i1..=i2 {
                        self.eval_coord_2f(u, v);
                        self.eval_coord_2f(u, v + dv);
                        u += du;
                    }
                    self.end();
                    v += dv;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::enums::*;
    use crate::Context;

    /// glMap2 with NULL points (main/eval.c `map2` has no NULL check): no error, the orders
    /// and domain are taken, GL_COEFF writes nothing, and evaluating the map cannot panic.
    #[test]
    fn map2_null_points() {
        let mut c = Context::new(8, 8);
        c.map_2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 3, 4, 0.0, 1.0, 12, 3, None);
        assert_eq!(c.get_error(), GL_NO_ERROR);
        assert_eq!(c.get_map_iv(GL_MAP2_VERTEX_3, GL_ORDER), Some(vec![4, 3]));
        assert_eq!(c.get_map_fv(GL_MAP2_VERTEX_3, GL_COEFF), Some(vec![]));
        c.enable(GL_MAP2_VERTEX_3);
        c.enable(GL_AUTO_NORMAL);
        c.map_grid_2f(4, 0.0, 1.0, 4, 0.0, 1.0);
        c.eval_mesh_2(GL_FILL, 0, 4, 0, 4);
        c.map_1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 2, None);
        assert_eq!(c.get_error(), GL_INVALID_VALUE);
    }
}
