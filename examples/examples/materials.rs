//! Black ambient + white diffuse + white specular vs black ambient + red diffuse + blue
//! specular, light at (−2, 2, 2, 1). Writes docs/gallery/material_white.png and
//! material_red_blue.png.
use examples::*;

fn main() {
    let black = [0.0, 0.0, 0.0, 1.0];
    let pairs = [
        ("material_white", [1.0, 1.0, 1.0, 1.0], [1.0, 1.0, 1.0, 1.0]),
        (
            "material_red_blue",
            [1.0, 0.0, 0.0, 1.0],
            [0.0, 0.0, 1.0, 1.0],
        ),
    ];
    for (name, diffuse, specular) in pairs {
        let mut ctx = setup();
        light(&mut ctx, 0, [-2.0, 2.0, 2.0, 1.0], [1.0; 4], [1.0; 4]);
        material(&mut ctx, black, diffuse, specular, 30.0);
        Sphere::new(0.6, 60, 60).draw(&mut ctx);
        save(&mut ctx, name);
    }
}
