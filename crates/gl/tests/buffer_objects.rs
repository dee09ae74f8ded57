//! Buffer objects through the Rust API (crates/gl/src/buffer.rs): arrays and indices from
//! buffers draw the image the same data draws from context-owned arrays, and later buffer
//! writes reach the next draw. (The C ABI's behaviour against Mesa is the conformance cases
//! buffer_object_errors and buffer_object_draw.)

mod common;

use gl::*;

const W: usize = 32;

fn floats(v: &[f32]) -> Vec<u8> {
    v.iter().flat_map(|f| f.to_ne_bytes()).collect()
}

const POS: [f32; 8] = [-0.8, -0.8, 0.8, -0.8, 0.8, 0.8, -0.8, 0.8];
const COL: [f32; 16] = [
    1.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 0.0, 1.0,
];
const IDX: [u32; 6] = [0, 1, 2, 0, 2, 3];

fn context() -> Context {
    let mut c = Context::new(W, W);
    c.clear(GL_COLOR_BUFFER_BIT);
    c.enable_client_state(GL_VERTEX_ARRAY);
    c.enable_client_state(GL_COLOR_ARRAY);
    c
}

fn owned(pos: &[f32], col: &[f32]) -> Vec<u8> {
    let mut c = context();
    c.vertex_pointer(2, GL_FLOAT, 0, ArraySource::from_f32(pos));
    c.color_pointer(4, GL_FLOAT, 0, ArraySource::from_f32(col));
    c.draw_elements_u32(GL_TRIANGLES, &IDX);
    common::read_rgba(&mut c, W, W)
}

#[test]
fn arrays_and_indices_from_buffers_draw_as_owned_arrays() {
    let mut c = context();
    let mut b = [0; 3];
    c.gen_buffers(3, &mut b);
    c.bind_buffer(GL_ARRAY_BUFFER, b[0]);
    let mut data = floats(&POS);
    data.extend(floats(&COL));
    c.buffer_data(
        GL_ARRAY_BUFFER,
        data.len() as isize,
        Some(&data),
        GL_STATIC_DRAW,
    );
    c.vertex_pointer(2, GL_FLOAT, 0, ArraySource::Client(0));
    c.color_pointer(4, GL_FLOAT, 0, ArraySource::Client(32));
    c.bind_buffer(GL_ARRAY_BUFFER, 0);
    let mut v = [0];
    c.get_integerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &mut v);
    assert_eq!(v[0], b[0] as i32);
    c.bind_buffer(GL_ELEMENT_ARRAY_BUFFER, b[1]);
    let idx: Vec<u8> = IDX.iter().flat_map(|i| i.to_ne_bytes()).collect();
    c.buffer_data(GL_ELEMENT_ARRAY_BUFFER, 24, Some(&idx), GL_STATIC_DRAW);
    c.draw_elements_offset(GL_TRIANGLES, 6, GL_UNSIGNED_INT, 0);
    assert_eq!(c.get_error(), GL_NO_ERROR);
    let image = common::read_rgba(&mut c, W, W);
    assert_eq!(image, owned(&POS, &COL));
    assert!(
        image.chunks(4).any(|p| p != [0, 0, 0, 0]),
        "something is drawn"
    );

    // A write through glBufferSubData reaches the next draw.
    let grey = [0.5f32; 4];
    c.bind_buffer(GL_ARRAY_BUFFER, b[0]);
    c.buffer_sub_data(GL_ARRAY_BUFFER, 32, 16, &floats(&grey));
    c.clear(GL_COLOR_BUFFER_BIT);
    c.draw_elements_offset(GL_TRIANGLES, 6, GL_UNSIGNED_INT, 0);
    let mut col = COL;
    col[..4].copy_from_slice(&grey);
    assert_eq!(common::read_rgba(&mut c, W, W), owned(&POS, &col));

    // Indices outside the element store draw nothing, without an error.
    c.clear(GL_COLOR_BUFFER_BIT);
    c.draw_elements_offset(GL_TRIANGLES, 6, GL_UNSIGNED_INT, 4);
    assert_eq!(c.get_error(), GL_NO_ERROR);
    assert!(common::read_rgba(&mut c, W, W)
        .chunks(4)
        .all(|p| p == [0, 0, 0, 0]));

    // Without an element buffer the offset form is an error.
    c.bind_buffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    c.draw_elements_offset(GL_TRIANGLES, 6, GL_UNSIGNED_INT, 0);
    assert_eq!(c.get_error(), GL_INVALID_OPERATION);
}
