//! Transform and lighting (GL 2.1 §2.11–2.14): object-space vertex → clip coordinates plus the
//! varyings the rasterizer interpolates, and the fragment-stage shaders that consume them.

pub mod lighting;
#[cfg(simd_kernel)]
mod powf;
pub mod texgen;

use glam::{Vec3, Vec4};
use std::mem::MaybeUninit;

use raster::setup::{PreparedVertex, Preparer};
use raster::{Shader, Vertex};

use crate::context::Context;
use crate::enums::*;
use crate::state::{set_material, Material};
use lighting::{normalize, LightingSetup};

/// Varying layout of the per-vertex (flat / Gouraud) path, ordered so that the common cases
/// interpolate a prefix: 4 (one-sided, single colour), 7 (+ secondary), 14 (two-sided).
pub(crate) mod gouraud {
    pub const FRONT: usize = 0;
    pub const FRONT_SECONDARY: usize = 4;
    pub const BACK: usize = 7;
    pub const BACK_SECONDARY: usize = 11;
    pub const COUNT: usize = 14;
}

/// Varying layout of the per-pixel Phong path (GL_WIN_phong_shading).
pub(crate) mod phong {
    pub const EYE: usize = 0;
    pub const NORMAL: usize = 3;
    pub const COLOR: usize = 6;
    pub const COUNT: usize = 10;
}

/// The per-vertex attributes a vertex is issued with.
#[derive(Clone, Copy, Debug)]
pub(crate) struct VertexAttribs {
    pub position: Vec4,
    pub normal: Vec3,
    pub color: Vec4,
    /// The secondary colour (RGB; its alpha plays no part) and, in w, the fog coordinate.
    pub secondary: Vec4,
    /// The colour comes from a colour array, so colour material tracks it per vertex.
    pub color_varies: bool,
}

impl VertexAttribs {
    /// Whether every attribute has the same bits (position first, where vertices differ).
    #[inline(always)]
    pub(crate) fn same_bits(&self, o: &VertexAttribs) -> bool {
        let b4 = |v: Vec4| v.to_array().map(f32::to_bits);
        b4(self.position) == b4(o.position)
            && self.normal.to_array().map(f32::to_bits) == o.normal.to_array().map(f32::to_bits)
            && b4(self.color) == b4(o.color)
            && b4(self.secondary) == b4(o.secondary)
            && self.color_varies == o.color_varies
    }

    /// A vertex at `position` with the current normal and colours (glVertex; arrays replace
    /// those they hold).
    #[inline(always)]
    pub(crate) fn current(current: &crate::state::Current, position: Vec4) -> Self {
        VertexAttribs {
            position,
            normal: current.normal,
            color: current.color,
            secondary: current.secondary_color.truncate().extend(current.fog_coord),
            color_varies: false,
        }
    }
}

/// Below this many vertices a batch is processed on the calling thread alone.
const PARALLEL_MIN_VERTICES: usize = 4096;
/// Vertices per parallel task.
const VERTEX_CHUNK: usize = 2048;

const _: () =
    assert!(gouraud::COUNT <= raster::MAX_VARYINGS && phong::COUNT <= raster::MAX_VARYINGS);

/// Appends the vertices `f` makes of `src` to `out` in order: `f(inputs, outputs)` fills
/// one output per input for runs of up to [`lighting::BATCH`] inputs, on the worker threads
/// when there are many (the results must depend on the inputs alone). With `prepared`, each
/// new vertex's [`PreparedVertex`] is appended there too, by the thread that made it (while
/// the vertex is in its cache). False, with `out` and `prepared` unchanged in length, when
/// `f` fails for any run.
pub(crate) fn map_vertices<T: Sync, const N: usize>(
    src: &[T],
    out: &mut Vec<Vertex<N>>,
    prepared: Option<(&mut Vec<PreparedVertex>, &Preparer)>,
    f: impl Fn(&[T], &mut [Vertex<N>]) -> bool + Sync,
) -> bool {
    map_vertices_on(src, out, prepared, f, true)
}

/// [`map_vertices`], on the calling thread alone unless `parallel`.
fn map_vertices_on<T: Sync, const N: usize>(
    src: &[T],
    out: &mut Vec<Vertex<N>>,
    prepared: Option<(&mut Vec<PreparedVertex>, &Preparer)>,
    f: impl Fn(&[T], &mut [Vertex<N>]) -> bool + Sync,
    parallel: bool,
) -> bool {
    let n = src.len();
    let start = out.len();
    out.reserve(n);
    // The outputs are written into the vectors' spare capacity by the threads that make them
    // (each first fills its own chunk with defaults); the calling thread writes none of them.
    let dst = &mut out.spare_capacity_mut()[..n];
    let (pstart, mut pdst, prep) = match prepared {
        Some((p, prep)) => {
            p.reserve(n);
            let len = p.len();
            (len, Some(p), Some(prep))
        }
        None => (0, None, None),
    };
    let pslots: &mut [MaybeUninit<PreparedVertex>] = match pdst {
        Some(ref mut p) => &mut p.spare_capacity_mut()[..n],
        None => &mut [],
    };
    let runs =
        |s: &[T], d: &mut [MaybeUninit<Vertex<N>>], pd: &mut [MaybeUninit<PreparedVertex>]| {
            for slot in d.iter_mut() {
                slot.write(Vertex::default());
            }
            // SAFETY: every element of `d` was initialized just above, and MaybeUninit<Vertex>
            // has Vertex's layout.
            let d = unsafe { &mut *(d as *mut [MaybeUninit<Vertex<N>>] as *mut [Vertex<N>]) };
            let ok = s
                .chunks(lighting::BATCH)
                .zip(d.chunks_mut(lighting::BATCH))
                .fold(true, |ok, (s, d)| f(s, d) && ok);
            if let Some(p) = prep {
                for (slot, v) in pd.iter_mut().zip(d.iter()) {
                    slot.write(p.prepare(v));
                }
            }
            ok
        };
    let ok = if !parallel || n < PARALLEL_MIN_VERTICES || raster::threads::raster_threads() < 2 {
        runs(src, dst, pslots)
    } else {
        use rayon::prelude::*;
        raster::threads::pool().install(|| {
            if prep.is_some() {
                src.par_chunks(VERTEX_CHUNK)
                    .zip(dst.par_chunks_mut(VERTEX_CHUNK))
                    .zip(pslots.par_chunks_mut(VERTEX_CHUNK))
                    .map(|((s, d), pd)| runs(s, d, pd))
                    .reduce(|| true, |a, b| a && b)
            } else {
                src.par_chunks(VERTEX_CHUNK)
                    .zip(dst.par_chunks_mut(VERTEX_CHUNK))
                    .map(|(s, d)| runs(s, d, &mut []))
                    .reduce(|| true, |a, b| a && b)
            }
        })
    };
    if ok {
        // SAFETY: `runs` initialized every one of the `n` slots after the old length: the
        // chunks of `dst` it was given cover it, and it fills each chunk whole.
        unsafe { out.set_len(start + n) };
        if let Some(p) = pdst {
            // SAFETY: with a preparer, `runs` got chunks covering `pslots` (`n` long, like
            // `src`) and wrote one slot per vertex of its chunk.
            unsafe { p.set_len(pstart + n) };
        }
    }
    ok
}

/// Where and how the vertex program writes the fog coordinate (§3.10; Mesa's
/// ffvertex_prog.c build_fog).
#[derive(Clone, Copy, Debug)]
pub(crate) struct FogOutput {
    /// The varying it is written to.
    pub slot: usize,
    pub src: raster::fragment::fog::FogCoordSource,
    /// The program builds the whole eye position anyway (lighting with a positional light
    /// or a local viewer), so eye z comes from it (`vertex_fog_coord`).
    pub eye_pos: bool,
    /// The modelview matrix, column-major.
    pub modelview: [f32; 16],
}

/// Where and how the vertex program writes one unit's texture coordinates (§2.11.4, Mesa's
/// ffvertex_prog.c build_texture_transform).
#[derive(Clone, Copy, Debug)]
pub(crate) struct TexOutput {
    pub unit: usize,
    /// The first of the four varyings (s, t, r, q).
    pub slot: usize,
    pub gen: texgen::TexGenUnit,
}

/// The texture-coordinate outputs of a draw and what their generation reads.
#[derive(Clone, Debug, Default)]
pub(crate) struct TexOutputs {
    pub units: Vec<TexOutput>,
    /// Some unit generates coordinates: the eye position and the transformed normal.
    pub normals: Option<texgen::NormalState>,
    /// The modelview matrix, column-major (texgen's eye position).
    pub modelview: [f32; 16],
}

/// Per-vertex transform and lighting for one state (§2.11–2.14), specialised once per draw.
pub(crate) struct VertexProgram {
    d: std::sync::Arc<crate::context::Derived>,
    phong: bool,
    lighting_on: bool,
    clamp: bool,
    color_sum: bool,
    normalize_on: bool,
    rescale_on: bool,
    /// glColorMaterial's (faces, attributes) when enabled.
    tracked: Option<(u8, u8)>,
    mats: [Material; 2],
    fog: Option<FogOutput>,
    /// Texture coordinates (wide vertices only: [`VertexProgram::run_wide`]).
    tex: TexOutputs,
}

impl VertexProgram {
    /// Transforms and lights `a` into `out` (same length): runs of [`lighting::BATCH`]
    /// vertices lit with the materials of the draw go through
    /// [`lighting::LightingSetup::light_batch`], the rest through [`VertexProgram::run`]
    /// (identical results).
    pub(crate) fn run_batch<const N: usize>(&self, a: &[VertexAttribs], out: &mut [Vertex<N>]) {
        let batch = a.len() == lighting::BATCH
            && self.lighting_on
            && !self.phong
            && (self.tracked.is_none() || !a.iter().any(|a| a.color_varies));
        if !batch {
            for (o, a) in out.iter_mut().zip(a) {
                *o = self.run(a);
            }
            return;
        }
        self.lit_batch(a, out);
        for (o, a) in out.iter_mut().zip(a) {
            self.finish(a, o);
        }
    }

    /// [`Self::run_batch`] for a full batch lit in lanes: clip position and colours.
    #[inline(always)]
    fn lit_batch<const N: usize>(&self, a: &[VertexAttribs], out: &mut [Vertex<N>]) {
        let d = &*self.d;
        let mut eye = [Vec3::ZERO; lighting::BATCH];
        let mut n = [Vec3::ZERO; lighting::BATCH];
        for k in 0..lighting::BATCH {
            out[k].clip = (d.mvp * a[k].position).to_array();
            (eye[k], n[k]) = self.eye_and_normal(&a[k]);
        }
        let lit: [lighting::LitColors; lighting::BATCH] = if d.lighting.two_side {
            let [front, back] = d.lighting.light_batch(&self.mats, &eye, &n);
            std::array::from_fn(|k| lighting::LitColors::two_sided(front[k], back[k]))
        } else {
            let front = d.lighting.light_front_batch(&self.mats[0], &eye, &n);
            front.map(lighting::LitColors::one_sided)
        };
        for (o, lit) in out.iter_mut().zip(&lit) {
            put_lit(&mut o.var, lit);
        }
    }

    /// Eye-space position (V.xyz, not divided by V.w: mesa-behaviour.md §1.1) and the
    /// transformed, normalized or rescaled normal.
    #[inline(always)]
    fn eye_and_normal(&self, a: &VertexAttribs) -> (Vec3, Vec3) {
        let d = &*self.d;
        let eye = (d.modelview * a.position).truncate();
        let mut n = d.normal_matrix * a.normal;
        if self.normalize_on {
            n = normalize(n);
        } else if self.rescale_on {
            n *= d.rescale;
        }
        (eye, n)
    }

    /// Transforms and lights `attrs` in order, appending to `out` (and, with a preparer,
    /// each vertex's prepared form to its vector): [`map_vertices`] of [`Self::run_batch`].
    pub(crate) fn light<const N: usize>(
        &self,
        attrs: &[VertexAttribs],
        out: &mut Vec<Vertex<N>>,
        prepared: Option<(&mut Vec<PreparedVertex>, &Preparer)>,
    ) {
        map_vertices(attrs, out, prepared, |a, o| {
            self.run_batch(a, o);
            true
        });
    }

    /// [`Self::light`] on the calling thread alone (for work that must not wait on other
    /// worker-thread tasks: `crate::raster_job::Ahead`).
    pub(crate) fn light_here<const N: usize>(
        &self,
        attrs: &[VertexAttribs],
        out: &mut Vec<Vertex<N>>,
        prepared: Option<(&mut Vec<PreparedVertex>, &Preparer)>,
    ) {
        map_vertices_on(
            attrs,
            out,
            prepared,
            |a, o| {
                self.run_batch(a, o);
                true
            },
            false,
        );
    }

    /// Transforms and lights one vertex.
    #[inline]
    pub(crate) fn run<const N: usize>(&self, a: &VertexAttribs) -> Vertex<N> {
        let mut v = self.run_colors(a);
        self.finish(a, &mut v);
        v
    }

    /// [`VertexProgram::run`] of a vertex with the texture coordinates `tc` of every unit:
    /// each textured unit's coordinates after generation and the texture matrix.
    pub(crate) fn run_wide<const N: usize>(
        &self,
        a: &VertexAttribs,
        tc: &[Vec4; crate::texture::MAX_TEXTURE_COORD_UNITS],
    ) -> Vertex<N> {
        let mut v = self.run(a);
        let t = &self.tex;
        let obj = a.position.to_array();
        let (eye, n) = match &t.normals {
            Some(ns) => (
                texgen::eye_position(&t.modelview, obj),
                texgen::transformed_normal(ns, a.normal.to_array()),
            ),
            None => ([0.0; 4], [0.0; 3]),
        };
        for u in &t.units {
            let c = texgen::texgen_vertex(&u.gen, obj, eye, n, tc[u.unit].to_array());
            v.var[u.slot..u.slot + 4].copy_from_slice(&c);
        }
        v
    }

    /// The varyings after the colours: the fog coordinate.
    #[inline(always)]
    fn finish<const N: usize>(&self, a: &VertexAttribs, v: &mut Vertex<N>) {
        if let Some(f) = &self.fog {
            v.var[f.slot] = raster::fragment::fog::vertex_fog_coord(
                f.src,
                &f.modelview,
                a.position.to_array(),
                f.eye_pos,
                a.secondary.w,
            );
        }
    }

    /// Clip position and colours of one vertex.
    #[inline(always)]
    fn run_colors<const N: usize>(&self, a: &VertexAttribs) -> Vertex<N> {
        let d = &*self.d;
        let mut v = Vertex {
            clip: (d.mvp * a.position).to_array(),
            ..Vertex::default()
        };
        if !self.lighting_on {
            let mut c = a.color;
            let mut s = if self.color_sum {
                a.secondary
            } else {
                Vec4::ZERO
            };
            if self.clamp {
                c = c.clamp(Vec4::ZERO, Vec4::ONE);
                s = s.clamp(Vec4::ZERO, Vec4::ONE);
            }
            put(&mut v.var, gouraud::FRONT, &c.to_array());
            put(&mut v.var, gouraud::BACK, &c.to_array());
            put(
                &mut v.var,
                gouraud::FRONT_SECONDARY,
                &s.truncate().to_array(),
            );
            put(
                &mut v.var,
                gouraud::BACK_SECONDARY,
                &s.truncate().to_array(),
            );
            return v;
        }
        let (eye, n) = self.eye_and_normal(a);
        if self.phong {
            put(&mut v.var, phong::EYE, &eye.to_array());
            put(&mut v.var, phong::NORMAL, &n.to_array());
            put(&mut v.var, phong::COLOR, &a.color.to_array());
            return v;
        }
        let lit = match self.tracked.filter(|_| a.color_varies) {
            Some((faces, attrs)) => {
                let mut mats = self.mats;
                set_material(&mut mats, faces, attrs, a.color);
                d.lighting.light(&mats, eye, n)
            }
            None => d.lighting.light(&self.mats, eye, n),
        };
        put_lit(&mut v.var, &lit);
        v
    }
}

impl Context {
    /// True when the per-pixel Phong path is selected and lighting is on.
    pub(crate) fn phong_active(&self) -> bool {
        self.lighting.shade_model == GL_PHONG_WIN && self.lighting.lighting
    }

    /// Transforms and lights one vertex (§2.11, §2.14).
    pub(crate) fn process_vertex<const N: usize>(&mut self, a: &VertexAttribs) -> Vertex<N> {
        self.vertex_program().run(a)
    }

    /// Transforms and lights one vertex into a wide vertex, with its texture coordinates.
    pub(crate) fn process_vertex_wide(&mut self, a: &VertexAttribs) -> raster::WideVertex {
        let p = match self.wide_program.take() {
            Some(p) => p,
            None => Box::new(self.wide_vertex_program()),
        };
        let v = p.run_wide(a, &self.current.tex_coord);
        self.wide_program = Some(p);
        v
    }

    /// Whether draws use wide vertices (texture coordinates): with texturing, or always when
    /// `FIXEDGL_WIDE_VERTICES` is set (a test switch: the same pixels through the wide path).
    pub(crate) fn wide_vertices(&self) -> bool {
        static FORCED: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
        *FORCED.get_or_init(|| std::env::var("FIXEDGL_WIDE_VERTICES").is_ok_and(|v| v != "0"))
            || !self.sampling_units().is_empty()
    }

    /// Transforms and lights `attrs` in order, appending to `out`.
    pub(crate) fn process_vertices<const N: usize>(
        &mut self,
        attrs: &[VertexAttribs],
        out: &mut Vec<Vertex<N>>,
        prepared: Option<(&mut Vec<PreparedVertex>, &Preparer)>,
    ) {
        self.vertex_program().light(attrs, out, prepared);
    }

    /// The per-vertex program for the current state (derived state brought up to date).
    pub(crate) fn vertex_program(&mut self) -> VertexProgram {
        self.derived();
        self.vertex_program_ref()
    }

    /// [`Context::vertex_program`] with the texture-coordinate outputs wide vertices carry.
    pub(crate) fn wide_vertex_program(&mut self) -> VertexProgram {
        let tex = self.tex_outputs();
        let mut p = self.vertex_program();
        p.tex = tex;
        p
    }

    /// [`Context::vertex_program`] when the derived state is known to be up to date
    /// (`derived()` called since the last state change).
    pub(crate) fn vertex_program_ref(&self) -> VertexProgram {
        let d = self.derived.clone().expect("derived state computed");
        let fog = self.fog_output(&d);
        VertexProgram {
            d,
            phong: self.lighting.shade_model == GL_PHONG_WIN && self.lighting.lighting,
            lighting_on: self.lighting.lighting,
            clamp: self.lighting.clamp_vertex_color,
            color_sum: self.raster.color_sum,
            normalize_on: self.lighting.normalize,
            rescale_on: self.lighting.rescale_normal,
            tracked: self.lighting.tracked_material(),
            mats: self.lighting.material,
            fog,
            tex: TexOutputs::default(),
        }
    }
    /// Replaces Phong varyings (eye position, normal, colour) by the colours lit at the vertex,
    /// for primitives that GL_WIN_phong_shading lights per vertex (points and lines).
    pub(crate) fn light_phong_vertices<const N: usize>(&mut self, verts: &mut [Vertex<N>]) {
        let cm = self.lighting.tracked_material();
        let base = self.lighting.material;
        let setup = &self.derived().lighting;
        for v in verts {
            let eye = Vec3::from_slice(&v.var[phong::EYE..phong::EYE + 3]);
            let n = Vec3::from_slice(&v.var[phong::NORMAL..phong::NORMAL + 3]);
            let mut mats = base;
            if let Some((faces, attrs)) = cm {
                let c = Vec4::from_slice(&v.var[phong::COLOR..phong::COLOR + 4]);
                set_material(&mut mats, faces, attrs, c);
            }
            let lit = setup.light(&mats, eye, n);
            put_lit(&mut v.var, &lit);
        }
    }

    /// Where the varyings after the colours begin: after the Gouraud layout's colours the
    /// state needs, or after the whole Gouraud layout with Phong (whose points and lines are
    /// lit into the Gouraud layout at their vertices, `light_phong_vertices`).
    pub(crate) fn extras_at(&self) -> usize {
        if self.phong_active() {
            gouraud::COUNT
        } else {
            self.gouraud_shader().1
        }
    }

    /// The fog coordinate's varying, when the draw fogs.
    pub(crate) fn fog_slot(&self) -> Option<usize> {
        self.fog_enabled().then(|| self.extras_at())
    }

    /// The first varying of the `k`-th textured unit's coordinates: after the fog
    /// coordinate.
    pub(crate) fn tex_slot(&self, k: usize) -> usize {
        self.extras_at() + self.fog_enabled() as usize + 4 * k
    }

    /// How many varyings a draw whose colour source reads `colors` interpolates: the colours,
    /// then after [`Context::extras_at`] the fog coordinate and each textured unit's four
    /// coordinates.
    pub(crate) fn varying_count(&self, colors: usize) -> usize {
        let units = self.sampling_units().len();
        if units > 0 {
            self.tex_slot(units)
        } else {
            match self.fog_slot() {
                Some(f) => f + 1,
                None => colors,
            }
        }
    }

    /// The texture-coordinate outputs of the vertex program for the current state.
    fn tex_outputs(&mut self) -> TexOutputs {
        let units: Vec<usize> = self.sampling_units().iter().map(|u| u.unit).collect();
        if units.is_empty() {
            return TexOutputs::default();
        }
        let outs: Vec<TexOutput> = units
            .iter()
            .enumerate()
            .map(|(k, &unit)| TexOutput {
                unit,
                slot: self.tex_slot(k),
                gen: self.texgen_unit(unit),
            })
            .collect();
        let normals = outs.iter().any(|u| u.gen.generates()).then(|| {
            let l = &self.lighting;
            let eye_texgen = outs.iter().any(|u| u.gen.needs_eye());
            let mv = self.transform.modelview.top_matrix_mut();
            mv.analyse();
            let length_preserving = mv.is_length_preserving();
            let lighting_eye = l.lighting
                && (l.local_viewer
                    || l.lights.iter().any(|li| li.enabled && li.position.w != 0.0)
                    || !length_preserving);
            self.texgen_normal_state(eye_texgen || lighting_eye)
        });
        let modelview = self.derived().modelview.to_cols_array();
        TexOutputs {
            units: outs,
            normals,
            modelview,
        }
    }

    /// The fog output of the vertex program, when the draw fogs.
    fn fog_output(&self, d: &crate::context::Derived) -> Option<FogOutput> {
        use raster::fragment::fog::FogCoordSource as S;
        let slot = self.fog_slot()?;
        let f = &self.fog;
        let src = if f.coord_src == GL_FOG_COORD {
            S::FogCoord
        } else {
            match f.distance_mode {
                GL_EYE_PLANE => S::DepthSigned,
                crate::api::fog::GL_EYE_RADIAL_NV => S::DepthRadial,
                _ => S::DepthAbs,
            }
        };
        let l = &self.lighting;
        // build_lighting asks for the eye position for positional lights and a local viewer.
        let eye_pos = l.lighting
            && !self.phong_active()
            && (l.local_viewer || l.lights.iter().any(|li| li.enabled && li.position.w != 0.0));
        Some(FogOutput {
            slot,
            src,
            eye_pos,
            modelview: d.modelview.to_cols_array(),
        })
    }

    /// The fragment program of the current state (texture environments, colour sum, fog),
    /// when it is not the colour sum alone.
    pub(crate) fn fragment_program(
        &self,
    ) -> Option<std::sync::Arc<raster::fragment::program::FragmentProgram>> {
        use raster::fragment::fog::{Fog, FogMode};
        use raster::fragment::program::{FragmentProgram, TexturedUnit};
        use raster::fragment::texenv::{TexEnvProgram, TexEnvState};
        let units = self.sampling_units();
        let fog_slot = self.fog_slot();
        if units.is_empty() && fog_slot.is_none() {
            return None;
        }
        let f = &self.fog;
        let fog = fog_slot.map(|_| Fog {
            mode: match f.mode {
                GL_LINEAR => FogMode::Linear,
                GL_EXP2 => FogMode::Exp2,
                _ => FogMode::Exp,
            },
            start: f.start,
            end: f.end,
            density: f.density,
            color: f.color.to_array(),
        });
        let mut state = TexEnvState {
            color_sum: self.phong_active() || self.gouraud_key().1,
            fog,
            ..TexEnvState::default()
        };
        for u in &units {
            state.units[u.unit] =
                crate::texture::sampling::unit_env(&self.texture.fixed[u.unit].env, u.base_format);
        }
        // Building a program runs Mesa's optimisations: once per state.
        let mut cache = self.program_cache.borrow_mut();
        let program = match &*cache {
            Some((s, p)) if *s == state => p.clone(),
            _ => {
                let p = std::sync::Arc::new(TexEnvProgram::new(&state));
                *cache = Some((state, p.clone()));
                p
            }
        };
        let units = units
            .into_iter()
            .enumerate()
            .map(|(k, u)| TexturedUnit {
                unit: u.unit,
                texture: u.texture,
                sampler: u.sampler,
                coords: self.tex_slot(k),
            })
            .collect();
        Some(std::sync::Arc::new(FragmentProgram {
            units,
            program,
            fog_coord: fog_slot,
        }))
    }

    /// The flat/Gouraud colour-sum shader, specialised on which varyings the state needs.
    pub(crate) fn gouraud_shader(&self) -> (Box<dyn Shader>, usize) {
        match self.gouraud_key() {
            (false, false) => (
                Box::new(GouraudShader::<false, false>),
                gouraud::FRONT_SECONDARY,
            ),
            (false, true) => (Box::new(GouraudShader::<false, true>), gouraud::BACK),
            (true, false) => (Box::new(GouraudShader::<true, false>), gouraud::COUNT),
            (true, true) => (Box::new(GouraudShader::<true, true>), gouraud::COUNT),
        }
    }

    /// Which Gouraud shader the current state selects: (two-sided, secondary colour).
    pub(crate) fn gouraud_key(&self) -> (bool, bool) {
        let l = &self.lighting;
        let secondary = if l.lighting {
            l.separate_specular
        } else {
            self.raster.color_sum
        };
        (l.lighting && l.two_side, secondary)
    }

    /// The shader for the current state and how many varyings it reads.
    pub(crate) fn fragment_shader(&mut self) -> (Box<dyn Shader>, usize) {
        if self.phong_active() {
            let color_material = self.lighting.tracked_material();
            let mats = self.lighting.material;
            let setup = self.derived().lighting.clone();
            (
                Box::new(PhongShader {
                    setup,
                    mats,
                    color_material,
                }),
                phong::COUNT,
            )
        } else {
            self.gouraud_shader()
        }
    }
}

fn put(dst: &mut [f32], at: usize, v: &[f32]) {
    dst[at..at + v.len()].copy_from_slice(v);
}

/// Stores lit colours in the Gouraud varying layout.
fn put_lit(dst: &mut [f32], lit: &lighting::LitColors) {
    put(dst, gouraud::FRONT, &lit.front.to_array());
    put(dst, gouraud::BACK, &lit.back.to_array());
    put(
        dst,
        gouraud::FRONT_SECONDARY,
        &lit.front_secondary.to_array(),
    );
    put(dst, gouraud::BACK_SECONDARY, &lit.back_secondary.to_array());
}

/// Flat and Gouraud shading: the interpolated primary colour of the facing side and its
/// secondary colour, which the fragment pipeline's colour sum adds (§3.9). `TWO_SIDED` picks
/// the back colours on back faces; `SECONDARY` hands the secondary colour on.
pub(crate) struct GouraudShader<const TWO_SIDED: bool, const SECONDARY: bool>;

impl<const TWO_SIDED: bool, const SECONDARY: bool> Shader for GouraudShader<TWO_SIDED, SECONDARY> {
    #[inline]
    fn colors(&self, front_facing: bool, var: &[f32]) -> ([f32; 4], Option<[f32; 3]>) {
        let (c, s) = Self::layout(front_facing);
        (
            [var[c], var[c + 1], var[c + 2], var[c + 3]],
            SECONDARY.then(|| [var[s], var[s + 1], var[s + 2]]),
        )
    }

    fn color_varyings(&self, front_facing: bool) -> Option<raster::ColorVaryings> {
        let (c, s) = Self::layout(front_facing);
        Some(raster::ColorVaryings {
            primary: c,
            secondary: SECONDARY.then_some(s),
        })
    }
}

impl<const TWO_SIDED: bool, const SECONDARY: bool> GouraudShader<TWO_SIDED, SECONDARY> {
    /// The primary and secondary colours' first varyings for polygons of this facing.
    #[inline]
    fn layout(front_facing: bool) -> (usize, usize) {
        if TWO_SIDED && !front_facing {
            (gouraud::BACK, gouraud::BACK_SECONDARY)
        } else {
            (gouraud::FRONT, gouraud::FRONT_SECONDARY)
        }
    }
}

/// Per-pixel Phong shading (GL_WIN_phong_shading): the interpolated eye-space position and
/// normal are lit with the same [`LightingSetup::light`] the per-vertex path uses.
pub(crate) struct PhongShader {
    setup: LightingSetup,
    mats: [Material; 2],
    color_material: Option<(u8, u8)>,
}

impl Shader for PhongShader {
    fn colors(&self, front_facing: bool, var: &[f32]) -> ([f32; 4], Option<[f32; 3]>) {
        let eye = Vec3::from_slice(&var[phong::EYE..phong::EYE + 3]);
        let n = normalize(Vec3::from_slice(&var[phong::NORMAL..phong::NORMAL + 3]));
        let mut mats = self.mats;
        if let Some((faces, attrs)) = self.color_material {
            let c = Vec4::from_slice(&var[phong::COLOR..phong::COLOR + 4]);
            set_material(&mut mats, faces, attrs, c);
        }
        let lit = self.setup.light(&mats, eye, n);
        let (c, s) = if front_facing || !self.setup.two_side {
            (lit.front, lit.front_secondary)
        } else {
            (lit.back, lit.back_secondary)
        };
        (c.to_array(), Some(s.to_array()))
    }
}
