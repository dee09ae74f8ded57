//! A seeded fuzz run over the glTF loader (issue 26 item 5): small valid files (the gallery
//! scenes, the default scene, a .gltf with a data-URI buffer) mutated at random, byte by byte
//! and through their JSON (numbers swapped for boundary values, keys deleted, elements
//! duplicated), then loaded, posed (bind pose and an animation time), prepared and drawn at
//! 8×8. Every outcome must be a value (a scene or an error); no mutant may panic or take more
//! than a few seconds. Fixed seeds: the same mutants every run.

mod common;
use common::*;
use fixedgl::load::UriPolicy;
use fixedgl::options::RenderOptions;
use fixedgl::{asset, render, scene};
use serde_json::{json, Value};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// xorshift64* (Vigna 2016).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

/// The GLB's JSON and BIN chunks (or the whole file as JSON).
fn split(bytes: &[u8]) -> (Value, Option<Vec<u8>>) {
    if bytes.starts_with(b"glTF") {
        let jl = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
        let json = serde_json::from_slice(&bytes[20..20 + jl]).unwrap();
        let bin = bytes.get(20 + jl + 8..).map(|b| b.to_vec());
        (json, bin)
    } else {
        (serde_json::from_slice(bytes).unwrap(), None)
    }
}

fn join(json: &Value, bin: &Option<Vec<u8>>) -> Vec<u8> {
    let mut js = serde_json::to_vec(json).unwrap();
    let Some(bin) = bin else { return js };
    js.resize(js.len().next_multiple_of(4), b' ');
    let total = 12 + 8 + js.len() + 8 + bin.len();
    let mut g = Vec::with_capacity(total);
    g.extend_from_slice(b"glTF");
    g.extend_from_slice(&2u32.to_le_bytes());
    g.extend_from_slice(&(total as u32).to_le_bytes());
    g.extend_from_slice(&(js.len() as u32).to_le_bytes());
    g.extend_from_slice(b"JSON");
    g.extend_from_slice(&js);
    g.extend_from_slice(&(bin.len() as u32).to_le_bytes());
    g.extend_from_slice(b"BIN\0");
    g.extend_from_slice(bin);
    g
}

const BOUNDARY: &[f64] = &[
    0.0,
    -1.0,
    1.0,
    2.0,
    3.0,
    4.0,
    5.0,
    6.0,
    255.0,
    256.0,
    65535.0,
    65536.0,
    4294967295.0,
    4294967296.0,
    1e38,
    -1e38,
    1e-45,
    0.5,
    -0.0,
    3.4e38,
    1e300,
];

/// Replaces, deletes or duplicates something at a random place in the JSON tree.
fn mutate_json(v: &mut Value, rng: &mut Rng, depth: usize) {
    let descend = depth < 8 && rng.below(4) != 0;
    match v {
        Value::Object(m) if !m.is_empty() && descend => {
            let keys: Vec<String> = m.keys().cloned().collect();
            let k = &keys[rng.below(keys.len())];
            match rng.below(12) {
                0 => {
                    m.remove(k);
                }
                _ => mutate_json(m.get_mut(k).unwrap(), rng, depth + 1),
            }
        }
        Value::Array(a) if !a.is_empty() && descend => {
            let i = rng.below(a.len());
            match rng.below(10) {
                0 => {
                    let e = a[i].clone();
                    a.push(e);
                }
                1 => {
                    a.remove(i);
                }
                _ => mutate_json(&mut a[i], rng, depth + 1),
            }
        }
        _ => {
            *v = match rng.below(8) {
                0 => json!(null),
                1 => json!("x"),
                2 => json!([]),
                3 => json!({}),
                4 => json!(v.as_f64().map_or(7.0, |x| x + 1.0)),
                _ => json!(BOUNDARY[rng.below(BOUNDARY.len())]),
            }
        }
    }
}

fn mutant(seed: &[u8], rng: &mut Rng) -> Vec<u8> {
    match rng.below(5) {
        // Bytes flipped anywhere (header, JSON, binary chunk).
        0 => {
            let mut b = seed.to_vec();
            for _ in 0..1 + rng.below(8) {
                let i = rng.below(b.len());
                b[i] ^= 1 << rng.below(8);
            }
            b
        }
        // Truncated.
        1 => seed[..rng.below(seed.len())].to_vec(),
        // The binary chunk's bytes overwritten (bad floats, indices, counts).
        2 => {
            let (json, bin) = split(seed);
            let mut bin = bin.unwrap_or_default();
            if !bin.is_empty() {
                for _ in 0..1 + rng.below(16) {
                    let i = rng.below(bin.len());
                    bin[i] = [0x00, 0xFF, 0x7F, 0x80][rng.below(4)];
                }
            }
            join(&json, &Some(bin).filter(|b| !b.is_empty()))
        }
        // JSON edits.
        _ => {
            let (mut json, bin) = split(seed);
            for _ in 0..1 + rng.below(4) {
                mutate_json(&mut json, rng, 0);
            }
            join(&json, &bin)
        }
    }
}

fn seeds() -> Vec<(String, Vec<u8>)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/gallery/scenes");
    let mut v: Vec<(String, Vec<u8>)> = files(&dir)
        .into_iter()
        .map(|n| (n.clone(), std::fs::read(dir.join(&n)).unwrap()))
        .collect();
    v.push(("default_scene.glb".into(), fixedgl::DEFAULT_SCENE.to_vec()));
    let (mut doc, bin) = document(&[quad()], json!({}), vec![], json!({}));
    doc["buffers"][0]["uri"] = json!(format!(
        "data:application/octet-stream;base64,{}",
        base64(&bin)
    ));
    v.push(("quad.gltf".into(), serde_json::to_vec(&doc).unwrap()));
    v
}

/// Everything `fixedgl render` does with a file, short of writing the image.
fn run(bytes: &[u8], dir: &Path) -> Result<(), String> {
    let name = dir.join("fuzz.glb");
    let a = asset::load_bytes(bytes, Some(&name), UriPolicy::default()).map_err(|e| e.message)?;
    let opts = RenderOptions {
        width: 8,
        height: 8,
        ..Default::default()
    };
    let mut poses = vec![None];
    if !a.animations.is_empty() {
        poses.push(Some((0, 0.37)));
    }
    for at in poses {
        let s = scene::pose(&a, at).map_err(|e| e.message)?;
        let plan = render::prepare(&s, &opts, &s.bounds).map_err(|e| e.message)?;
        let vertices: usize = plan.draws.iter().map(|d| d.positions.len()).sum();
        if vertices <= 200_000 {
            render::draw(&plan, &opts, 0.3).map_err(|e| e.message)?;
        }
    }
    Ok(())
}

#[test]
fn mutated_files_never_panic() {
    let dir = tmpdir("fuzz");
    // FIXEDGL_FUZZ_PER_SEED raises the count for a long run.
    let per_seed: usize = std::env::var("FIXEDGL_FUZZ_PER_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(500);
    let (mut loaded, mut refused, mut panics) = (0, 0, Vec::<PathBuf>::new());
    let mut slowest = (Duration::ZERO, String::new());
    let quiet: Box<dyn Fn(&std::panic::PanicHookInfo) + Sync + Send> = Box::new(|_| {});
    let hook = std::panic::take_hook();
    std::panic::set_hook(quiet);
    for (si, (name, seed)) in seeds().iter().enumerate() {
        let mut rng = Rng(0x9E37_79B9_7F4A_7C15 ^ (si as u64 + 1).wrapping_mul(0x1000_0001));
        for k in 0..per_seed {
            let m = mutant(seed, &mut rng);
            let t = Instant::now();
            let r = std::panic::catch_unwind(|| run(&m, &dir));
            let dt = t.elapsed();
            if dt > slowest.0 {
                slowest = (dt, format!("{name} mutant {k}"));
            }
            match r {
                Ok(Ok(())) => loaded += 1,
                Ok(Err(msg)) => {
                    refused += 1;
                    assert!(
                        !msg.is_empty() && !msg.contains('\n'),
                        "{name} {k}: {msg:?}"
                    );
                }
                Err(_) => {
                    let p = dir.join(format!("panic-{name}-{k}"));
                    std::fs::write(&p, &m).unwrap();
                    panics.push(p);
                }
            }
        }
    }
    std::panic::set_hook(hook);
    eprintln!(
        "fuzz: {loaded} mutants loaded and drawn, {refused} refused with a message, {} panics; slowest {:?} ({})",
        panics.len(),
        slowest.0,
        slowest.1
    );
    assert!(
        panics.is_empty(),
        "mutants that panicked (saved): {panics:?}"
    );
    assert!(
        slowest.0 < Duration::from_secs(5),
        "slowest mutant: {slowest:?}"
    );
    // The mutations reach past the parser: a fair share still loads and draws.
    assert!(
        loaded > per_seed && refused > per_seed,
        "{loaded} loaded, {refused} refused"
    );
}
