#[path = "../api.rs"]
#[allow(dead_code)]
mod api;
#[path = "../scenes.rs"]
#[allow(dead_code)]
mod scenes;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args[1].parse().unwrap();
    let frames: usize = args[2].parse().unwrap();
    let s = &scenes::main_scenes()[n - 1];
    let mesh = s.mesh();
    let mut ctx = gl::Context::new(s.width, s.height);
    scenes::setup(&mut ctx, s, mesh.as_ref());
    let t = std::time::Instant::now();
    for _ in 0..frames {
        scenes::frame(&mut ctx, s, mesh.as_ref());
    }
    eprintln!(
        "{:.2} ms/frame",
        t.elapsed().as_secs_f64() * 1e3 / frames as f64
    );
}
