//! The fixed-function fragment program's arithmetic (GL 2.1 §3.8.13 texture environments and
//! GL_COMBINE, §3.9 colour sum, §3.10 fog) exactly as Mesa 22.3.6 llvmpipe computes it.
//!
//! Mesa generates a GLSL IR shader per state (`mesa/main/ff_fragment_shader.cpp`), lowers it
//! to scalar NIR and optimises it; `nir_opt_algebraic`'s inexact rewrites change the f32
//! rounding. [`TexEnvProgram::new`] does the same once per state: it derives combiner state
//! from the legacy modes (`texstate.c` calculate_derived_texenv), emits one scalar SSA graph,
//! runs the emulation of NIR's DCE/CSE/algebraic loop (the rules that fire on these shapes,
//! in the worklist order Mesa uses) and compiles the result into a flat instruction list
//! over a small register file. [`TexEnvProgram::eval`] runs it per fragment.
//!
//! The graph construction and the optimiser are a port of the reference model
//! docs/probes/texenv-fog/ref_texenv.c, which was verified bit-exact against llvmpipe; the
//! port reproduces its node creation order (the C compiler evaluates nested call arguments
//! right to left), which the worklist order depends on. Evidence and the rules:
//! docs/mesa-findings.md, "Texture environment and colour sum" and "Fog".

use super::fog::{fog_params, Fog, FogMode};

/// Texture units of the fixed-function pipeline (GL_MAX_TEXTURE_UNITS on llvmpipe).
pub const MAX_TEXTURE_UNITS: usize = 8;

/// The base internal format of a unit's texture, as the legacy environments see it. A depth
/// (or depth-stencil) texture takes its GL_DEPTH_TEXTURE_MODE (Luminance, Intensity, Alpha or
/// Red; `texstate.c:546`). Red and Rg behave as Rgb.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BaseFormat {
    Alpha,
    Luminance,
    LuminanceAlpha,
    Intensity,
    Red,
    Rg,
    Rgb,
    Rgba,
}

/// GL_TEXTURE_ENV_MODE.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum EnvMode {
    Replace,
    Modulate,
    Decal,
    Blend,
    Add,
    /// GL_COMBINE: the unit's [`Combine`] state.
    Combine,
}

/// GL_COMBINE_RGB / GL_COMBINE_ALPHA (the DOT3 functions are RGB only).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CombineFunc {
    Replace,
    Modulate,
    Add,
    AddSigned,
    Interpolate,
    Subtract,
    Dot3Rgb,
    Dot3Rgba,
    /// GL_DOT3_RGB_EXT (EXT_texture_env_dot3): as Dot3Rgb with GL_RGB_SCALE ignored.
    Dot3RgbExt,
    /// GL_DOT3_RGBA_EXT: as Dot3Rgba with both scales ignored.
    Dot3RgbaExt,
}

/// GL_SOURCEn_RGB / GL_SOURCEn_ALPHA.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Source {
    /// GL_TEXTURE: this unit's texel.
    Texture,
    /// GL_TEXTUREn (ARB_texture_env_crossbar), n < [`MAX_TEXTURE_UNITS`]. Naming a unit that
    /// is disabled is undefined in Mesa (the value is partly an NIR undef); here it reads 0.
    TextureUnit(u8),
    /// GL_CONSTANT: GL_TEXTURE_ENV_COLOR, clamped to [0, 1].
    Constant,
    /// GL_PRIMARY_COLOR.
    PrimaryColor,
    /// GL_PREVIOUS: the previous enabled unit's result (the primary colour on the first).
    Previous,
}

/// GL_OPERANDn_RGB / GL_OPERANDn_ALPHA (the alpha operands take only the ALPHA forms).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Operand {
    SrcColor,
    OneMinusSrcColor,
    SrcAlpha,
    OneMinusSrcAlpha,
}

/// One combiner argument: a source and its operand.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Arg {
    pub source: Source,
    pub operand: Operand,
}

/// A unit's GL_COMBINE state.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Combine {
    pub rgb: CombineFunc,
    pub alpha: CombineFunc,
    pub rgb_args: [Arg; 3],
    pub alpha_args: [Arg; 3],
    /// log2 of GL_RGB_SCALE (0, 1 or 2).
    pub rgb_shift: u8,
    /// log2 of GL_ALPHA_SCALE (0, 1 or 2).
    pub alpha_shift: u8,
}

impl Default for Combine {
    /// The GL defaults: MODULATE, sources TEXTURE, PREVIOUS, CONSTANT, RGB operands
    /// SRC_COLOR, SRC_COLOR, SRC_ALPHA, alpha operands SRC_ALPHA, scales 1.
    fn default() -> Self {
        let arg = |source, operand| Arg { source, operand };
        Combine {
            rgb: CombineFunc::Modulate,
            alpha: CombineFunc::Modulate,
            rgb_args: [
                arg(Source::Texture, Operand::SrcColor),
                arg(Source::Previous, Operand::SrcColor),
                arg(Source::Constant, Operand::SrcAlpha),
            ],
            alpha_args: [
                arg(Source::Texture, Operand::SrcAlpha),
                arg(Source::Previous, Operand::SrcAlpha),
                arg(Source::Constant, Operand::SrcAlpha),
            ],
            rgb_shift: 0,
            alpha_shift: 0,
        }
    }
}

/// One texture unit's environment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexUnitEnv {
    /// Texturing is enabled on the unit and its texture is complete (an incomplete texture
    /// counts as disabled, `texstate.c:838`). A disabled unit passes the previous colour.
    pub enabled: bool,
    /// The base format of the unit's texture (only the legacy modes read it).
    pub base_format: BaseFormat,
    pub mode: EnvMode,
    /// Read when `mode` is [`EnvMode::Combine`].
    pub combine: Combine,
    /// GL_TEXTURE_ENV_COLOR as given to glTexEnv (the program clamps it to [0, 1]).
    pub color: [f32; 4],
}

impl Default for TexUnitEnv {
    fn default() -> Self {
        TexUnitEnv {
            enabled: false,
            base_format: BaseFormat::Rgba,
            mode: EnvMode::Modulate,
            combine: Combine::default(),
            color: [0.0; 4],
        }
    }
}

/// Everything the fragment program depends on.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct TexEnvState {
    pub units: [TexUnitEnv; MAX_TEXTURE_UNITS],
    /// The secondary colour is added after the last unit: GL_COLOR_SUM is on, or lighting is
    /// on with GL_SEPARATE_SPECULAR_COLOR (`ff_fragment_shader.cpp:73`).
    pub color_sum: bool,
    /// The primary colour is not a per-vertex varying of the draw (Mesa then reads GL_PREVIOUS
    /// at the first unit from a uniform, a different SSA value from GL_PRIMARY_COLOR, which
    /// changes which rewrites apply): lighting off and no colour written per vertex (no
    /// colour array, no glColor inside glBegin/glEnd), see `filter_fp_input_mask`.
    pub primary_uniform: bool,
    /// Fog, when enabled.
    pub fog: Option<Fog>,
}

// ---------------------------------------------------------------- the scalar SSA graph

/// A leaf of the graph: an input of the fragment or a uniform of the program.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Leaf {
    /// Texel of unit `i / 4`, channel `i % 4`.
    Tex(u8),
    /// Env colour of unit `i / 4`, channel `i % 4`.
    Env(u8),
    /// Primary colour channel 0..4 (the varying) or 4..8 (the uniform, same value).
    Prim(u8),
    Sec(u8),
    FogC,
    FogP(u8),
    FogCol(u8),
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum NOp {
    Const(f32),
    Leaf(Leaf),
    Add,
    Mul,
    Neg,
    Max,
    Min,
    Exp2,
    /// NIR `fsub`, lowered to `a + -b` only when the algebraic pass reaches it.
    Sub,
}

impl NOp {
    fn is_alu(self) -> bool {
        !matches!(self, NOp::Const(_) | NOp::Leaf(_))
    }
    fn is_comm(self) -> bool {
        matches!(self, NOp::Add | NOp::Mul | NOp::Max | NOp::Min)
    }
    fn binary(self) -> bool {
        matches!(self, NOp::Add | NOp::Mul | NOp::Max | NOp::Min | NOp::Sub)
    }
    fn same_kind(self, o: NOp) -> bool {
        std::mem::discriminant(&self) == std::mem::discriminant(&o)
    }
}

#[derive(Clone, Copy, Debug)]
struct Node {
    op: NOp,
    a: usize,
    b: usize,
    removed: bool,
}

/// Position for a new instruction: appended, or inserted before an existing one.
#[derive(Clone, Copy)]
enum Pos {
    End,
    Before(usize),
}

/// Caps of the reference model (`TE_MAXN`, its worklist size and its pass limit).
const WORKLIST_CAP: usize = 8 * 4096;
const MAX_PASSES: usize = 50;

struct Dag {
    n: Vec<Node>,
    /// Program order (node indices, leaves included).
    order: Vec<usize>,
    out: [usize; 4],
    /// Skips the algebraic pass (tests only: the plain evaluation order).
    no_rules: bool,
}

impl Dag {
    fn emit(&mut self, op: NOp, a: usize, b: usize, pos: Pos) -> usize {
        // Leaves and constants are shared; ALU instructions are merged only by CSE.
        if !op.is_alu() {
            for (i, x) in self.n.iter().enumerate() {
                if x.removed {
                    continue;
                }
                match (x.op, op) {
                    (NOp::Const(k), NOp::Const(l)) if k == l => return i,
                    (NOp::Leaf(k), NOp::Leaf(l)) if k == l => return i,
                    _ => {}
                }
            }
        }
        let i = self.n.len();
        self.n.push(Node {
            op,
            a,
            b: if op.binary() { b } else { 0 },
            removed: false,
        });
        match pos {
            Pos::End => self.order.push(i),
            Pos::Before(p) => {
                let at = self.order.iter().position(|&o| o == p).unwrap_or(0);
                self.order.insert(at, i);
            }
        }
        i
    }
    fn leaf(&mut self, l: Leaf) -> usize {
        self.emit(NOp::Leaf(l), 0, 0, Pos::End)
    }
    fn k(&mut self, k: f32) -> usize {
        self.emit(NOp::Const(k), 0, 0, Pos::End)
    }
    fn neg(&mut self, a: usize) -> usize {
        self.emit(NOp::Neg, a, 0, Pos::End)
    }
    fn mul(&mut self, a: usize, b: usize) -> usize {
        self.emit(NOp::Mul, a, b, Pos::End)
    }
    fn add(&mut self, a: usize, b: usize) -> usize {
        self.emit(NOp::Add, a, b, Pos::End)
    }
    fn sub(&mut self, a: usize, b: usize) -> usize {
        self.emit(NOp::Sub, a, b, Pos::End)
    }
    /// fsat lowered: `min(max(a, 0), 1)`.
    fn sat(&mut self, a: usize) -> usize {
        let z = self.k(0.0);
        let o = self.k(1.0);
        let m = self.emit(NOp::Max, a, z, Pos::End);
        self.emit(NOp::Min, m, o, Pos::End)
    }

    fn konst(&self, v: usize) -> Option<f32> {
        match self.n[v].op {
            NOp::Const(k) => Some(k),
            _ => None,
        }
    }
    fn is_k(&self, v: usize, k: f32) -> bool {
        self.konst(v) == Some(k)
    }
    fn isop(&self, v: usize, op: NOp) -> bool {
        self.n[v].op.same_kind(op)
    }

    fn uses(&self, v: usize) -> usize {
        let mut u = 0;
        for x in &self.n {
            if x.removed || !x.op.is_alu() {
                continue;
            }
            u += (x.a == v) as usize;
            u += (x.op.binary() && x.b == v) as usize;
        }
        u + self.out.iter().filter(|&&o| o == v).count()
    }
    fn rewrite_uses(&mut self, from: usize, to: usize) {
        for x in &mut self.n {
            if x.removed || !x.op.is_alu() {
                continue;
            }
            if x.a == from {
                x.a = to;
            }
            if x.op.binary() && x.b == from {
                x.b = to;
            }
        }
        for o in &mut self.out {
            if *o == from {
                *o = to;
            }
        }
    }

    /// The rules of `nir_opt_algebraic.py` that fire on these shaders, tried on instruction
    /// `i`; the replacement value, if one applies.
    fn try_rules(&mut self, i: usize) -> Option<usize> {
        let x = self.n[i];
        let s = [x.a, x.b];
        let at = Pos::Before(i);
        match x.op {
            NOp::Neg => {
                if self.isop(x.a, NOp::Neg) {
                    return Some(self.n[x.a].a); // fneg(fneg a)
                }
                if let Some(k) = self.konst(x.a) {
                    return Some(self.emit(NOp::Const(-k), 0, 0, at));
                }
                None
            }
            NOp::Mul => {
                for f in 0..2 {
                    let (a, b) = (s[f], s[1 - f]);
                    if self.is_k(b, 1.0) {
                        return Some(a); // fmul(a, 1)
                    }
                    if self.is_k(b, 0.0) {
                        return Some(b); // ~fmul(a, 0)
                    }
                    if self.is_k(b, -1.0) {
                        return Some(self.emit(NOp::Neg, a, 0, at));
                    }
                }
                match (self.konst(s[0]), self.konst(s[1])) {
                    (Some(p), Some(q)) => Some(self.emit(NOp::Const(p * q), 0, 0, at)),
                    _ => None,
                }
            }
            NOp::Sub => {
                if let (Some(p), Some(q)) = (self.konst(s[0]), self.konst(s[1])) {
                    return Some(self.emit(NOp::Const(p - q), 0, 0, at));
                }
                // :1637 fsub(a, b) -> fadd(a, fneg b)
                let nb = self.emit(NOp::Neg, s[1], 0, at);
                Some(self.emit(NOp::Add, s[0], nb, at))
            }
            NOp::Max | NOp::Min => match (self.konst(s[0]), self.konst(s[1])) {
                (Some(p), Some(q)) => {
                    let k = if x.op == NOp::Max {
                        fmax(p, q)
                    } else {
                        fmin(p, q)
                    };
                    Some(self.emit(NOp::Const(k), 0, 0, at))
                }
                _ => None,
            },
            NOp::Add => self.try_add_rules(i, s),
            _ => None,
        }
    }

    fn try_add_rules(&mut self, i: usize, s: [usize; 2]) -> Option<usize> {
        let at = Pos::Before(i);
        if let (Some(p), Some(q)) = (self.konst(s[0]), self.konst(s[1])) {
            return Some(self.emit(NOp::Const(p + q), 0, 0, at));
        }
        for f in 0..2 {
            if self.is_k(s[1 - f], 0.0) {
                return Some(s[f]); // ~fadd(a, 0)
            }
        }
        // :153 ~fadd(fmul(a, b), fmul(a, c)) -> fmul(a, fadd(b, c))
        for comb in 0..8 {
            let p = s[comb & 1];
            let q = s[1 - (comb & 1)];
            if !self.isop(p, NOp::Mul) || !self.isop(q, NOp::Mul) {
                break;
            }
            let (np, nq) = (self.n[p], self.n[q]);
            let (pa, pb) = if comb & 2 != 0 {
                (np.b, np.a)
            } else {
                (np.a, np.b)
            };
            let (qa, qc) = if comb & 4 != 0 {
                (nq.b, nq.a)
            } else {
                (nq.a, nq.b)
            };
            if pa == qa {
                let sum = self.emit(NOp::Add, pb, qc, at);
                return Some(self.emit(NOp::Mul, pa, sum, at));
            }
        }
        // :169 ~fadd(fneg(a), a) -> 0
        for f in 0..2 {
            if self.isop(s[f], NOp::Neg) && self.n[s[f]].a == s[1 - f] {
                return Some(self.emit(NOp::Const(0.0), 0, 0, at));
            }
        }
        // :173 ~fadd(fneg(a), fadd(a, b)) -> b;  :174 ~fadd(a, fadd(fneg(a), b)) -> b
        for f in 0..2 {
            let (a, y) = (s[f], s[1 - f]);
            if !self.isop(y, NOp::Add) {
                continue;
            }
            for g in 0..2 {
                let ny = self.n[y];
                let (u, v) = if g != 0 { (ny.b, ny.a) } else { (ny.a, ny.b) };
                if self.isop(a, NOp::Neg) && self.n[a].a == u {
                    return Some(v);
                }
                if self.isop(u, NOp::Neg) && self.n[u].a == a {
                    return Some(v);
                }
            }
        }
        // :1659 / :1660 ~fadd(is_used_once)(fadd(is_used_once)(a !#, b fmul | b !#), #c)
        //   -> fadd(fadd(a, c), b)
        for rule in 0..2 {
            if self.uses(i) != 1 {
                break;
            }
            for comb in 0..4 {
                let inner = s[comb & 1];
                let c = s[1 - (comb & 1)];
                if !self.isop(inner, NOp::Add) || self.konst(c).is_none() || self.uses(inner) != 1 {
                    continue;
                }
                let ni = self.n[inner];
                let (a, b) = if comb & 2 != 0 {
                    (ni.b, ni.a)
                } else {
                    (ni.a, ni.b)
                };
                if self.konst(a).is_some() {
                    continue;
                }
                let ok = if rule == 0 {
                    self.isop(b, NOp::Mul)
                } else {
                    self.konst(b).is_none()
                };
                if !ok {
                    continue;
                }
                let ac = self.emit(NOp::Add, a, c, at);
                return Some(self.emit(NOp::Add, ac, b, at));
            }
        }
        // :1675 ~fadd(#a, fadd(b !#, #c)) -> fadd(fadd(a, c), b)
        // :1676 ~fadd(#a, fneg(fadd(b !#, #c))) -> fadd(fadd(a, fneg c), fneg b)
        for comb in 0..4 {
            let a = s[comb & 1];
            let mut y = s[1 - (comb & 1)];
            if self.konst(a).is_none() {
                continue;
            }
            let mut neg = false;
            if self.isop(y, NOp::Neg) {
                neg = true;
                y = self.n[y].a;
            }
            if !self.isop(y, NOp::Add) {
                continue;
            }
            let ny = self.n[y];
            let (b, c) = if comb & 2 != 0 {
                (ny.b, ny.a)
            } else {
                (ny.a, ny.b)
            };
            if self.konst(b).is_some() || self.konst(c).is_none() {
                continue;
            }
            if !neg {
                let ac = self.emit(NOp::Add, a, c, at);
                return Some(self.emit(NOp::Add, ac, b, at));
            }
            // The model's operands are evaluated right to left: fneg b first.
            let nb = self.emit(NOp::Neg, b, 0, at);
            let nc = self.emit(NOp::Neg, c, 0, at);
            let anc = self.emit(NOp::Add, a, nc, at);
            return Some(self.emit(NOp::Add, anc, nb, at));
        }
        // :1687 ~fadd(fadd(is_used_once)(a fmul, b fmul), c !fmul) -> fadd(fadd(a, c), b)
        for comb in 0..4 {
            let inner = s[comb & 1];
            let c = s[1 - (comb & 1)];
            if !self.isop(inner, NOp::Add) || self.isop(c, NOp::Mul) || self.uses(inner) != 1 {
                continue;
            }
            let ni = self.n[inner];
            let (a, b) = if comb & 2 != 0 {
                (ni.b, ni.a)
            } else {
                (ni.a, ni.b)
            };
            if !self.isop(a, NOp::Mul) || !self.isop(b, NOp::Mul) {
                continue;
            }
            let ac = self.emit(NOp::Add, a, c, at);
            return Some(self.emit(NOp::Add, ac, b, at));
        }
        None
    }

    /// Dead code elimination to a fixpoint: every ALU instruction no output depends on.
    fn dce(&mut self) -> bool {
        let mut live = vec![false; self.n.len()];
        let mut stack: Vec<usize> = self.out.to_vec();
        while let Some(v) = stack.pop() {
            if live[v] {
                continue;
            }
            live[v] = true;
            let x = self.n[v];
            if x.op.is_alu() {
                stack.push(x.a);
                if x.op.binary() {
                    stack.push(x.b);
                }
            }
        }
        let mut progress = false;
        for (i, x) in self.n.iter_mut().enumerate() {
            if !x.removed && x.op.is_alu() && !live[i] {
                x.removed = true;
                progress = true;
            }
        }
        progress
    }

    /// nir_opt_cse: a later instruction equal to an earlier one (commutative operands in
    /// either order) is replaced by it.
    fn cse(&mut self) -> bool {
        let mut progress = false;
        for p in 0..self.order.len() {
            let i = self.order[p];
            let x = self.n[i];
            if x.removed || !x.op.is_alu() {
                continue;
            }
            for q in p + 1..self.order.len() {
                let j = self.order[q];
                let y = self.n[j];
                if y.removed || !y.op.same_kind(x.op) {
                    continue;
                }
                let x = self.n[i];
                if (y.a == x.a && y.b == x.b) || (x.op.is_comm() && y.a == x.b && y.b == x.a) {
                    self.rewrite_uses(j, i);
                    self.n[j].removed = true;
                    progress = true;
                }
            }
        }
        progress
    }

    /// One nir_opt_algebraic pass: the worklist starts with every instruction, last first
    /// (`nir_search.c:940`); a rewrite queues the users of the replacement.
    fn algebraic(&mut self) -> bool {
        if self.no_rules {
            return false;
        }
        let mut wl: Vec<usize> = Vec::with_capacity(self.order.len() * 2);
        let mut done = vec![false; self.n.len()];
        for &i in self.order.iter().rev() {
            if !self.n[i].removed && self.n[i].op.is_alu() {
                wl.push(i);
            }
        }
        let mut head = 0;
        let mut progress = false;
        while head < wl.len() {
            let i = wl[head];
            head += 1;
            if self.n[i].removed || done.get(i).copied().unwrap_or(false) {
                continue;
            }
            let Some(r) = self.try_rules(i) else { continue };
            if r == i {
                continue;
            }
            progress = true;
            self.rewrite_uses(i, r);
            self.n[i].removed = true;
            if done.len() < self.n.len() {
                done.resize(self.n.len(), false);
            }
            done[i] = true;
            for j in 0..self.n.len() {
                if wl.len() >= WORKLIST_CAP {
                    break;
                }
                let y = self.n[j];
                if !y.removed && y.op.is_alu() && (y.a == r || (y.op.binary() && y.b == r)) {
                    wl.push(j);
                }
            }
        }
        progress
    }

    fn optimize(&mut self) {
        for _ in 0..MAX_PASSES {
            let mut p = self.dce();
            p |= self.cse();
            p |= self.algebraic();
            if !p {
                break;
            }
        }
        self.dce();
    }
}

// ---------------------------------------------------------------- program construction

/// Combiner state of one enabled unit after the legacy modes are derived.
struct UnitCombine {
    rgb: CombineFunc,
    alpha: CombineFunc,
    rgb_args: [Arg; 3],
    alpha_args: [Arg; 3],
    rgb_shift: u32,
    alpha_shift: u32,
}

/// `texstate.c:172` calculate_derived_texenv: a legacy mode as combiner state.
fn derive(u: &TexUnitEnv) -> UnitCombine {
    use BaseFormat as F;
    use CombineFunc as C;
    use Operand as O;
    use Source as S;
    if u.mode == EnvMode::Combine {
        let c = &u.combine;
        let (mut rs, mut a_s) = (c.rgb_shift as u32, c.alpha_shift as u32);
        match c.rgb {
            C::Dot3RgbExt => rs = 0,
            C::Dot3RgbaExt => (rs, a_s) = (0, 0),
            _ => {}
        }
        return UnitCombine {
            rgb: c.rgb,
            alpha: c.alpha,
            rgb_args: c.rgb_args,
            alpha_args: c.alpha_args,
            rgb_shift: rs,
            alpha_shift: a_s,
        };
    }
    let f = u.base_format;
    let mut s_rgb = [S::Texture, S::Previous, S::Constant];
    let mut s_a = [S::Texture, S::Previous, S::Constant];
    let mut o_rgb = [O::SrcColor, O::SrcColor, O::SrcAlpha];
    let mut o_a = [O::SrcAlpha; 3];
    match f {
        F::Alpha => s_rgb[0] = S::Previous,
        F::Luminance | F::Red | F::Rg | F::Rgb => s_a[0] = S::Previous,
        F::LuminanceAlpha | F::Intensity | F::Rgba => {}
    }
    let (mrgb, ma) = match u.mode {
        EnvMode::Replace | EnvMode::Modulate => {
            let m = if u.mode == EnvMode::Replace {
                C::Replace
            } else {
                C::Modulate
            };
            (if f == F::Alpha { C::Replace } else { m }, m)
        }
        EnvMode::Decal => {
            s_a[0] = S::Previous;
            let mut mrgb = C::Interpolate;
            match f {
                F::Alpha | F::Luminance | F::LuminanceAlpha | F::Intensity => {
                    s_rgb[0] = S::Previous
                }
                F::Red | F::Rg | F::Rgb => mrgb = C::Replace,
                F::Rgba => s_rgb[2] = S::Texture,
            }
            (mrgb, C::Replace)
        }
        EnvMode::Blend => {
            if f == F::Alpha {
                (C::Replace, C::Modulate)
            } else {
                let mut ma = C::Modulate;
                if f == F::Intensity {
                    ma = C::Interpolate;
                    s_a[0] = S::Constant;
                    o_a[2] = O::SrcAlpha;
                }
                s_rgb[2] = S::Texture;
                s_a[2] = S::Texture;
                s_rgb[0] = S::Constant;
                o_rgb[2] = O::SrcColor;
                (C::Interpolate, ma)
            }
        }
        EnvMode::Add | EnvMode::Combine => (
            if f == F::Alpha { C::Replace } else { C::Add },
            if f == F::Intensity {
                C::Add
            } else {
                C::Modulate
            },
        ),
    };
    let arg = |source, operand| Arg { source, operand };
    UnitCombine {
        rgb: if s_rgb[0] != S::Previous {
            mrgb
        } else {
            C::Replace
        },
        alpha: if s_a[0] != S::Previous {
            ma
        } else {
            C::Replace
        },
        rgb_args: [0, 1, 2].map(|k| arg(s_rgb[k], o_rgb[k])),
        alpha_args: [0, 1, 2].map(|k| arg(s_a[k], o_a[k])),
        rgb_shift: 0,
        alpha_shift: 0,
    }
}

fn nargs(m: CombineFunc) -> usize {
    match m {
        CombineFunc::Replace => 1,
        CombineFunc::Interpolate => 3,
        _ => 2,
    }
}

fn is_dot3(m: CombineFunc) -> bool {
    use CombineFunc as C;
    matches!(m, C::Dot3Rgb | C::Dot3Rgba | C::Dot3RgbExt | C::Dot3RgbaExt)
}

fn is_dot3_rgba(m: CombineFunc) -> bool {
    matches!(m, CombineFunc::Dot3Rgba | CombineFunc::Dot3RgbaExt)
}

/// `need_saturate` (`ff_fragment_shader.cpp:126`).
fn need_sat(m: CombineFunc) -> bool {
    !matches!(
        m,
        CombineFunc::Replace | CombineFunc::Modulate | CombineFunc::Interpolate
    )
}

struct Builder<'a> {
    d: Dag,
    st: &'a TexEnvState,
}

impl Builder<'_> {
    /// Channel `c` of a combiner source with its operand applied.
    fn src_chan(&mut self, unit: usize, a: Arg, c: usize, prev: &[usize; 4]) -> usize {
        let comp = match a.operand {
            Operand::SrcAlpha | Operand::OneMinusSrcAlpha => 3,
            _ => c,
        };
        let tex = |d: &mut Dag, st: &TexEnvState, tu: usize| {
            if tu < MAX_TEXTURE_UNITS && st.units[tu].enabled {
                d.leaf(Leaf::Tex((tu * 4 + comp) as u8))
            } else {
                d.k(0.0) // dummy_tex
            }
        };
        let v = match a.source {
            Source::Texture => tex(&mut self.d, self.st, unit),
            Source::TextureUnit(n) => tex(&mut self.d, self.st, n as usize),
            Source::Constant => self.d.leaf(Leaf::Env((unit * 4 + comp) as u8)),
            Source::PrimaryColor => self.d.leaf(Leaf::Prim(comp as u8)),
            Source::Previous => prev[comp],
        };
        match a.operand {
            Operand::OneMinusSrcColor | Operand::OneMinusSrcAlpha => {
                let one = self.d.k(1.0);
                self.d.sub(one, v)
            }
            _ => v,
        }
    }

    fn combine_chan(
        &mut self,
        unit: usize,
        mode: CombineFunc,
        args: &[Arg; 3],
        c: usize,
        prev: &[usize; 4],
    ) -> usize {
        if is_dot3(mode) {
            // t = src*2 + -1 per component; fdot3 lowered z first.
            let mut t0 = [0; 3];
            let mut t1 = [0; 3];
            for k in 0..3 {
                let s0 = self.src_chan(unit, args[0], k, prev);
                let s1 = self.src_chan(unit, args[1], k, prev);
                t0[k] = self.two_x_minus_one(s0);
                t1[k] = self.two_x_minus_one(s1);
            }
            let m2 = self.d.mul(t0[2], t1[2]);
            let m1 = self.d.mul(t0[1], t1[1]);
            let m0 = self.d.mul(t0[0], t1[0]);
            let s = self.d.add(m2, m1);
            return self.d.add(s, m0);
        }
        let mut a = [0; 3];
        for (i, slot) in a.iter_mut().enumerate().take(nargs(mode)) {
            *slot = self.src_chan(unit, args[i], c, prev);
        }
        match mode {
            CombineFunc::Replace => a[0],
            CombineFunc::Modulate => self.d.mul(a[0], a[1]),
            CombineFunc::Add => self.d.add(a[0], a[1]),
            CombineFunc::AddSigned => {
                let h = self.d.k(-0.5);
                let s = self.d.add(a[0], a[1]);
                self.d.add(s, h)
            }
            CombineFunc::Subtract => self.d.sub(a[0], a[1]),
            _ => {
                // INTERPOLATE: a0*a2 + a1*(1-a2), the second product built first.
                let one = self.d.k(1.0);
                let omc = self.d.sub(one, a[2]);
                let m1 = self.d.mul(a[1], omc);
                let m0 = self.d.mul(a[0], a[2]);
                self.d.add(m0, m1)
            }
        }
    }

    fn two_x_minus_one(&mut self, s: usize) -> usize {
        let m1 = self.d.k(-1.0);
        let two = self.d.k(2.0);
        let m = self.d.mul(s, two);
        self.d.add(m, m1)
    }

    fn build(&mut self) {
        let st = self.st;
        let mut prev = [0; 4];
        for (c, p) in prev.iter_mut().enumerate() {
            let k = if st.primary_uniform { 4 + c } else { c };
            *p = self.d.leaf(Leaf::Prim(k as u8));
        }
        for un in 0..MAX_TEXTURE_UNITS {
            let unit = &st.units[un];
            if !unit.enabled {
                continue;
            }
            let u = derive(unit);
            let (rs, a_s) = (u.rgb_shift, u.alpha_shift);
            let rsat = rs == 0 && need_sat(u.rgb);
            let asat = a_s == 0 && need_sat(u.alpha);
            let mut r = [0; 4];
            if is_dot3_rgba(u.rgb) {
                let mut v = self.combine_chan(un, u.rgb, &u.rgb_args, 0, &prev);
                if rsat {
                    v = self.d.sat(v);
                }
                r = [v; 4];
            } else {
                for (c, rc) in r.iter_mut().enumerate().take(3) {
                    *rc = self.combine_chan(un, u.rgb, &u.rgb_args, c, &prev);
                    if rsat {
                        *rc = self.d.sat(*rc);
                    }
                }
                r[3] = self.combine_chan(un, u.alpha, &u.alpha_args, 3, &prev);
                if asat {
                    r[3] = self.d.sat(r[3]);
                }
            }
            if rs != 0 || a_s != 0 {
                for (c, rc) in r.iter_mut().enumerate() {
                    let sh = if c == 3 { a_s } else { rs };
                    let k = self.d.k((1u32 << sh) as f32);
                    let m = self.d.mul(*rc, k);
                    *rc = self.d.sat(m);
                }
            }
            prev = r;
        }
        if st.color_sum {
            for (c, p) in prev.iter_mut().enumerate().take(3) {
                let sec = self.d.leaf(Leaf::Sec(c as u8));
                *p = self.d.add(*p, sec);
            }
        }
        if let Some(fog) = st.fog {
            let fc = self.d.leaf(Leaf::FogC);
            let f = match fog.mode {
                FogMode::Linear => {
                    let p1 = self.d.leaf(Leaf::FogP(1));
                    let p0 = self.d.leaf(Leaf::FogP(0));
                    let m = self.d.mul(fc, p0);
                    self.d.add(m, p1)
                }
                FogMode::Exp => {
                    let p2 = self.d.leaf(Leaf::FogP(2));
                    let m = self.d.mul(fc, p2);
                    let n = self.d.neg(m);
                    self.d.emit(NOp::Exp2, n, 0, Pos::End)
                }
                FogMode::Exp2 => {
                    let p3 = self.d.leaf(Leaf::FogP(3));
                    let t = self.d.mul(fc, p3);
                    let tt = self.d.mul(t, t);
                    let n = self.d.neg(tt);
                    self.d.emit(NOp::Exp2, n, 0, Pos::End)
                }
            };
            let f = self.d.sat(f);
            let one = self.d.k(1.0);
            let omf = self.d.sub(one, f);
            // fogcolor*(1-f) + colour*f, the second product built first.
            for (c, p) in prev.iter_mut().enumerate().take(3) {
                let mc = self.d.mul(*p, f);
                let col = self.d.leaf(Leaf::FogCol(c as u8));
                let mf = self.d.mul(col, omf);
                *p = self.d.add(mf, mc);
            }
        }
        self.d.out = prev;
    }
}

// ---------------------------------------------------------------- the compiled program

/// A group of inputs loaded into consecutive registers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Group {
    Primary,
    Secondary,
    FogCoord,
    Texel(u8),
}

/// A fragment's inputs.
struct Frag<'a> {
    primary: &'a [f32; 4],
    secondary: &'a [f32; 3],
    texels: &'a [[f32; 4]; MAX_TEXTURE_UNITS],
    fog_coord: f32,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Op {
    Add,
    Mul,
    Neg,
    Max,
    Min,
    Exp2,
    Sub,
}

/// `r[d] = op(r[a], r[b])`, denormal results flushed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Ins {
    op: Op,
    d: u16,
    a: u16,
    b: u16,
}

/// Where a constant register's value comes from (see [`TexEnvProgram::update_values`]).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Value {
    Const(f32),
    /// Env colour of unit `i / 4`, channel `i % 4`, clamped.
    Env(u8),
    FogP(u8),
    /// Fog colour channel, clamped.
    FogCol(u8),
}

/// The fixed-function fragment program of one [`TexEnvState`]: the texture environments,
/// the colour sum and fog as an optimised list of scalar f32 instructions. Build it once per
/// state change ([`TexEnvProgram::new`]); [`TexEnvProgram::eval`] computes a fragment's
/// colour without allocating.
///
/// Registers: the groups of inputs read (`loads`: group, first register), then the constants
/// and uniforms (`init`, from `init_base`), then the temporaries.
#[derive(Clone, Debug, PartialEq)]
pub struct TexEnvProgram {
    code: Vec<Ins>,
    loads: Vec<(Group, u16)>,
    init_base: u16,
    init: Vec<f32>,
    init_from: Vec<Value>,
    regs: usize,
    out: [u16; 4],
    units_read: u8,
    reads_secondary: bool,
    reads_fog_coord: bool,
    /// The optimised expression of each output channel, for [`std::fmt::Display`].
    text: [String; 4],
}

impl TexEnvProgram {
    /// The program of `state`.
    pub fn new(state: &TexEnvState) -> Self {
        Self::build(state, false)
    }

    /// The program without `nir_opt_algebraic`'s rewrites (plain evaluation order), for
    /// tests that show the rewrites matter.
    #[doc(hidden)]
    pub fn new_without_rewrites(state: &TexEnvState) -> Self {
        Self::build(state, true)
    }

    fn build(state: &TexEnvState, no_rules: bool) -> Self {
        let mut b = Builder {
            d: Dag {
                n: Vec::with_capacity(256),
                order: Vec::with_capacity(256),
                out: [0; 4],
                no_rules,
            },
            st: state,
        };
        b.build();
        b.d.optimize();
        compile(&b.d, state)
    }

    /// Takes the env colours and fog start, end, density and colour of `state`, which must
    /// otherwise equal the state the program was built from ([`same_structure`]): these are
    /// uniforms of the program, so a change of them needs no rebuild.
    pub fn update_values(&mut self, state: &TexEnvState) {
        for (v, from) in self.init.iter_mut().zip(&self.init_from) {
            *v = value_of(*from, state);
        }
    }

    /// The fragment colour before the final clamp and conversion, from its primary colour,
    /// its secondary colour (None reads as 0), the texels of the units as the sampler returns
    /// them (only the units in [`TexEnvProgram::units_read`] are read) and its fog
    /// coordinate (as interpolated; the vertex stage already took |.|).
    #[inline]
    pub fn eval(
        &self,
        primary: [f32; 4],
        secondary: Option<[f32; 3]>,
        texels: &[[f32; 4]; MAX_TEXTURE_UNITS],
        fog_coord: f32,
    ) -> [f32; 4] {
        let s = secondary.unwrap_or([0.0; 3]);
        let f = Frag {
            primary: &primary,
            secondary: &s,
            texels,
            fog_coord,
        };
        if self.regs <= 16 {
            self.run::<16>(&f)
        } else if self.regs <= 64 {
            self.run::<64>(&f)
        } else if self.regs <= 256 {
            self.run::<256>(&f)
        } else if self.regs <= 4096 {
            self.run::<4096>(&f)
        } else {
            // No state comes near this (the most seen is under 100); kept so that any program
            // evaluates.
            let mut r = vec![0.0f32; self.regs.next_power_of_two()];
            self.run_in(&mut r, &f)
        }
    }

    #[inline(always)]
    fn run<const N: usize>(&self, f: &Frag) -> [f32; 4] {
        let mut r = [0.0f32; N];
        self.run_in(&mut r, f)
    }

    /// The program over the register file `r` (its length a power of two, at least
    /// `self.regs`): indices are masked, which removes the bounds checks and changes nothing.
    #[inline(always)]
    fn run_in(&self, r: &mut [f32], f: &Frag) -> [f32; 4] {
        let m = r.len() - 1;
        for &(g, base) in &self.loads {
            let b = base as usize;
            match g {
                Group::Primary => (0..4).for_each(|k| r[(b + k) & m] = f.primary[k]),
                Group::Secondary => (0..3).for_each(|k| r[(b + k) & m] = f.secondary[k]),
                Group::FogCoord => r[b & m] = f.fog_coord,
                Group::Texel(u) => {
                    let t = &f.texels[u as usize % MAX_TEXTURE_UNITS];
                    (0..4).for_each(|k| r[(b + k) & m] = t[k]);
                }
            }
        }
        let base = self.init_base as usize;
        for (k, &v) in self.init.iter().enumerate() {
            r[(base + k) & m] = v;
        }
        for i in &self.code {
            let a = r[i.a as usize & m];
            let b = r[i.b as usize & m];
            r[i.d as usize & m] = apply(i.op, a, b);
        }
        self.out.map(|o| r[o as usize & m])
    }

    /// Bit n set: the program reads unit n's texel.
    pub fn units_read(&self) -> u8 {
        self.units_read
    }

    /// The program reads the secondary colour (the colour sum is on).
    pub fn reads_secondary(&self) -> bool {
        self.reads_secondary
    }

    /// The program reads the fog coordinate (fog is on).
    pub fn reads_fog_coord(&self) -> bool {
        self.reads_fog_coord
    }

    /// Instructions per fragment.
    pub fn len(&self) -> usize {
        self.code.len()
    }

    /// Registers the program uses (inputs, constants and temporaries).
    #[doc(hidden)]
    pub fn registers(&self) -> usize {
        self.regs
    }

    /// The program is a pass-through of its inputs (no instruction).
    pub fn is_empty(&self) -> bool {
        self.code.is_empty()
    }
}

#[inline(always)]
fn apply(op: Op, a: f32, b: f32) -> f32 {
    ftz(match op {
        Op::Add => a + b,
        Op::Mul => a * b,
        Op::Neg => -a,
        Op::Max => fmax(a, b),
        Op::Min => fmin(a, b),
        Op::Exp2 => super::fog::exp2(a),
        Op::Sub => a - b,
    })
}

/// `a` and `b` build the same program up to its uniforms (env colours; fog start, end,
/// density and colour), so that [`TexEnvProgram::update_values`] turns one into the other.
pub fn same_structure(a: &TexEnvState, b: &TexEnvState) -> bool {
    let unit = |u: &TexUnitEnv| TexUnitEnv {
        color: [0.0; 4],
        ..*u
    };
    let fog = |f: Option<Fog>| f.map(|f| f.mode);
    a.units.iter().map(unit).eq(b.units.iter().map(unit))
        && a.color_sum == b.color_sum
        && a.primary_uniform == b.primary_uniform
        && fog(a.fog) == fog(b.fog)
}

fn value_of(v: Value, st: &TexEnvState) -> f32 {
    match v {
        Value::Const(k) => k,
        Value::Env(k) => clamp01(st.units[k as usize / 4].color[k as usize % 4]),
        Value::FogP(k) => st
            .fog
            .map_or(0.0, |f| fog_params(f.start, f.end, f.density)[k as usize]),
        Value::FogCol(k) => clamp01(st.fog.map_or(0.0, |f| f.color[k as usize])),
    }
}

/// Prints the optimised expression of each output channel, e.g.
/// `out.x = (((tex0.x * tex0.w) + sec.x) + (prim.x * (1 + -tex0.w)))`.
impl std::fmt::Display for TexEnvProgram {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for (c, t) in self.text.iter().enumerate() {
            writeln!(f, "out.{} = {}", ['x', 'y', 'z', 'w'][c], t)?;
        }
        Ok(())
    }
}

fn expr(d: &Dag, i: usize) -> String {
    let x = d.n[i];
    let ch = |k: u8| ['x', 'y', 'z', 'w'][k as usize % 4];
    let bin = |op: &str| format!("({} {} {})", expr(d, x.a), op, expr(d, x.b));
    match x.op {
        NOp::Const(k) => format!("{k}"),
        NOp::Leaf(Leaf::Tex(k)) => format!("tex{}.{}", k / 4, ch(k)),
        NOp::Leaf(Leaf::Env(k)) => format!("env{}.{}", k / 4, ch(k)),
        NOp::Leaf(Leaf::Prim(k)) => {
            format!("prim{}.{}", if k < 4 { "" } else { "_uniform" }, ch(k))
        }
        NOp::Leaf(Leaf::Sec(k)) => format!("sec.{}", ch(k)),
        NOp::Leaf(Leaf::FogC) => "fogc".into(),
        NOp::Leaf(Leaf::FogP(k)) => format!("fogp{k}"),
        NOp::Leaf(Leaf::FogCol(k)) => format!("fogcol.{}", ch(k)),
        NOp::Add => bin("+"),
        NOp::Mul => bin("*"),
        NOp::Sub => bin("-"),
        NOp::Neg => format!("-{}", expr(d, x.a)),
        NOp::Max => format!("max({}, {})", expr(d, x.a), expr(d, x.b)),
        NOp::Min => format!("min({}, {})", expr(d, x.a), expr(d, x.b)),
        NOp::Exp2 => format!("exp2({})", expr(d, x.a)),
    }
}

/// Registers for the optimised graph: one per input read and per constant or uniform, then
/// temporaries reused after their last read (linear scan in program order).
fn compile(d: &Dag, st: &TexEnvState) -> TexEnvProgram {
    let code_nodes: Vec<usize> = d
        .order
        .iter()
        .copied()
        .filter(|&i| !d.n[i].removed && d.n[i].op.is_alu())
        .collect();
    // The leaves read, in first-use order (operands, then outputs).
    let mut leaves: Vec<usize> = Vec::new();
    let mut seen = vec![false; d.n.len()];
    let mut note = |v: usize, leaves: &mut Vec<usize>| {
        if !d.n[v].op.is_alu() && !seen[v] {
            seen[v] = true;
            leaves.push(v);
        }
    };
    for &i in &code_nodes {
        let x = d.n[i];
        note(x.a, &mut leaves);
        if x.op.binary() {
            note(x.b, &mut leaves);
        }
    }
    for &o in &d.out {
        note(o, &mut leaves);
    }
    // Input groups in a fixed order, each in consecutive registers.
    let mut used = [false; 3 + MAX_TEXTURE_UNITS];
    let group_of = |l: Leaf| match l {
        Leaf::Prim(_) => Some(0),
        Leaf::Sec(_) => Some(1),
        Leaf::FogC => Some(2),
        Leaf::Tex(k) => Some(3 + k as usize / 4),
        _ => None,
    };
    for &v in &leaves {
        if let NOp::Leaf(l) = d.n[v].op {
            if let Some(g) = group_of(l) {
                used[g] = true;
            }
        }
    }
    let mut loads = Vec::new();
    let mut first = [0u16; 3 + MAX_TEXTURE_UNITS];
    let mut next = 0usize;
    for (g, &u) in used.iter().enumerate() {
        if !u {
            continue;
        }
        let (group, size) = match g {
            0 => (Group::Primary, 4),
            1 => (Group::Secondary, 3),
            2 => (Group::FogCoord, 1),
            _ => (Group::Texel((g - 3) as u8), 4),
        };
        first[g] = next as u16;
        loads.push((group, next as u16));
        next += size;
    }
    let init_base = next;
    let mut init_from: Vec<Value> = Vec::new();
    let mut reg: Vec<Option<u16>> = vec![None; d.n.len()];
    for &v in &leaves {
        let r = match d.n[v].op {
            NOp::Leaf(l) => match (l, group_of(l)) {
                (Leaf::Prim(k), Some(g)) => first[g] as usize + k as usize % 4,
                (Leaf::Sec(k), Some(g)) => first[g] as usize + k as usize,
                (Leaf::FogC, Some(g)) => first[g] as usize,
                (Leaf::Tex(k), Some(g)) => first[g] as usize + k as usize % 4,
                (Leaf::Env(k), _) => {
                    init_from.push(Value::Env(k));
                    init_base + init_from.len() - 1
                }
                (Leaf::FogP(k), _) => {
                    init_from.push(Value::FogP(k));
                    init_base + init_from.len() - 1
                }
                (Leaf::FogCol(k), _) => {
                    init_from.push(Value::FogCol(k));
                    init_base + init_from.len() - 1
                }
                _ => unreachable!("every input leaf has a group"),
            },
            NOp::Const(k) => {
                init_from.push(Value::Const(k));
                init_base + init_from.len() - 1
            }
            _ => unreachable!("only leaves"),
        };
        reg[v] = Some(r as u16);
    }
    let units_read = (0..MAX_TEXTURE_UNITS).fold(0u8, |m, u| m | ((used[3 + u] as u8) << u));
    let reads_secondary = used[1];
    let reads_fog_coord = used[2];
    let mut last = vec![0usize; d.n.len()];
    for (p, &i) in code_nodes.iter().enumerate() {
        let x = d.n[i];
        last[x.a] = p;
        if x.op.binary() {
            last[x.b] = p;
        }
    }
    for &o in &d.out {
        last[o] = usize::MAX;
    }
    let mut next = init_base + init_from.len();
    let mut free: Vec<u16> = Vec::new();
    let mut code = Vec::with_capacity(code_nodes.len());
    for (p, &i) in code_nodes.iter().enumerate() {
        let x = d.n[i];
        let a = reg[x.a].expect("operand computed before use");
        let b = if x.op.binary() {
            reg[x.b].expect("operand computed before use")
        } else {
            a
        };
        for (o, used) in [(x.a, true), (x.b, x.op.binary() && x.b != x.a)] {
            if used && d.n[o].op.is_alu() && last[o] == p {
                free.push(reg[o].unwrap());
            }
        }
        let dst = free.pop().unwrap_or_else(|| {
            next += 1;
            (next - 1) as u16
        });
        reg[i] = Some(dst);
        let op = match x.op {
            NOp::Add => Op::Add,
            NOp::Mul => Op::Mul,
            NOp::Neg => Op::Neg,
            NOp::Max => Op::Max,
            NOp::Min => Op::Min,
            NOp::Exp2 => Op::Exp2,
            NOp::Sub => Op::Sub,
            NOp::Const(_) | NOp::Leaf(_) => unreachable!(),
        };
        code.push(Ins { op, d: dst, a, b });
    }
    TexEnvProgram {
        code,
        loads,
        init_base: init_base as u16,
        init: init_from.iter().map(|&v| value_of(v, st)).collect(),
        init_from,
        regs: next,
        out: d.out.map(|o| reg[o].unwrap()),
        units_read,
        reads_secondary,
        reads_fog_coord,
        text: d.out.map(|o| expr(d, o)),
    }
}

// ---------------------------------------------------------------- helpers

/// llvmpipe's shaders run with denormals flushed (`lp_rast.c:1113`): a denormal result is 0
/// of the same sign.
#[inline(always)]
fn ftz(v: f32) -> f32 {
    if v.abs() < f32::MIN_POSITIVE {
        0.0 * v
    } else {
        v
    }
}

/// `fmaxf` as glibc computes it (the reference model's): the other operand when one is
/// NaN, else `a` unless `b > a` (max(−0, +0) is −0, max(+0, −0) is +0).
#[inline(always)]
fn fmax(a: f32, b: f32) -> f32 {
    if a.is_nan() || b > a {
        b
    } else {
        a
    }
}

/// `fminf` as glibc computes it: the other operand when one is NaN, else `a` unless `b < a`.
#[inline(always)]
fn fmin(a: f32, b: f32) -> f32 {
    if a.is_nan() || b < a {
        b
    } else {
        a
    }
}

/// The model's clamp: NaN stays NaN.
fn clamp01(v: f32) -> f32 {
    v.clamp(0.0, 1.0)
}
