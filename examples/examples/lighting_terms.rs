//! Ambient only → ambient + diffuse → ambient + diffuse + specular, on one sphere.
//! Writes docs/gallery/terms_{ambient,diffuse,specular}.png.
use examples::*;
use gl::*;

fn main() {
    let steps: [(&str, [f32; 4], [f32; 4]); 3] = [
        ("terms_ambient", [0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, 1.0]),
        ("terms_diffuse", [0.2, 0.35, 0.9, 1.0], [0.0, 0.0, 0.0, 1.0]),
        (
            "terms_specular",
            [0.2, 0.35, 0.9, 1.0],
            [1.0, 1.0, 1.0, 1.0],
        ),
    ];
    for (name, diffuse, specular) in steps {
        let mut ctx = setup();
        ctx.light_model_fv(GL_LIGHT_MODEL_AMBIENT, &[0.5, 0.5, 0.5, 1.0]);
        light(&mut ctx, 0, [1.0, 1.0, 2.0, 0.0], [1.0; 4], [1.0; 4]);
        material(&mut ctx, [0.3, 0.3, 0.8, 1.0], diffuse, specular, 40.0);
        Sphere::new(0.6, 40, 40).draw(&mut ctx);
        save(&mut ctx, name);
    }
}
