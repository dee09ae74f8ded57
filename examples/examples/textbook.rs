//! The lecture's worked example, printed: Gouraud intensity interpolation and Phong normal
//! interpolation on scan line y = 1 of the triangle P1 = (1, 2), P2 = (5, 0), P3 = (3, 4).
use examples::textbook::{rasterized_gouraud, worked_example, PhongModel};
use glam::Vec3;

fn main() {
    let m = PhongModel::lecture();
    println!("Vertex intensities from the model (the lecture rounds them to 0.26, 0.34, 0.43):");
    for (name, n) in [
        ("N1", Vec3::Y),
        ("N2", Vec3::Z),
        ("N3", Vec3::new(0.0, 0.7, 0.7)),
    ] {
        println!("  I({name} = {n:?}) = {:.4}", m.intensity(n));
    }
    for (title, x5) in [
        ("with the lecture's x5 = 4", Some(4.0)),
        ("with the true edge crossing", None),
    ] {
        let w = worked_example(x5);
        println!("\nScan line y = 1, {title} (x4 = {}, x5 = {}):", w.x4, w.x5);
        println!(
            "  Gouraud: I4 = {:.4}  I5 = {:.4}  Ip(3.5, 1) = {:.4}",
            w.i4, w.i5, w.ip
        );
        let f = |v: Vec3| format!("({:.3}, {:.3}, {:.3})", v.x, v.y, v.z);
        println!(
            "  Phong:   N4 = {}  N5 = {}  Np = {}",
            f(w.n4),
            f(w.n5),
            f(w.np)
        );
        println!(
            "  Phong:   Ip = Ka·Ia + IL·(Kd·N·L + Ks·(R·V)^ns) = {:.4}  (Gouraud gave {:.4})",
            w.ip_phong, w.ip
        );
    }
    println!(
        "\nfixedgl's rasterizer (GL_SMOOTH, float colour buffer) at p = (3.5, 1): {:.4}",
        rasterized_gouraud()
    );
}
