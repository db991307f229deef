//! The buffers of an array draw come back for the next one (`reusable_array_data`,
//! `reusable_indices`), except when a display list keeps them; the drawing is unchanged.

use glimmer::{ArrayData, Context, Vec4, gl};

fn triangle_data(mut data: ArrayData) -> ArrayData {
    data.positions.extend([Vec4::new(-0.5, -0.5, 0.0, 1.0), Vec4::new(0.5, -0.5, 0.0, 1.0), Vec4::new(0.0, 0.5, 0.0, 1.0)]);
    data.colors.get_or_insert_with(Vec::new).extend([Vec4::new(1.0, 0.0, 0.0, 1.0); 3]);
    data
}

#[test]
fn array_buffers_are_reused_unless_a_list_keeps_them() {
    let mut c = Context::new(16, 16).unwrap();
    // Nothing drawn yet: new, empty buffers.
    assert_eq!(c.reusable_array_data().positions.capacity(), 0);
    let (data, mut idx) = (c.reusable_array_data(), c.reusable_indices());
    idx.extend([2, 1, 0]);
    c.gl_draw_array_data(gl::TRIANGLES, triangle_data(data), Some(idx));
    // The same buffers, emptied, with their capacity.
    let again = c.reusable_array_data();
    assert!(again.positions.is_empty() && again.positions.capacity() >= 3);
    assert!(again.colors.as_ref().is_some_and(|v| v.is_empty() && v.capacity() >= 3));
    let mut indices = c.reusable_indices();
    assert!(indices.is_empty() && indices.capacity() >= 3);
    indices.extend([0, 1, 2]);
    // Drawn in a COMPILE_AND_EXECUTE list: the list holds the data, nothing comes back.
    c.gl_new_list(1, gl::COMPILE_AND_EXECUTE);
    c.gl_draw_array_data(gl::TRIANGLES, triangle_data(again), Some(indices));
    c.gl_end_list();
    assert_eq!(c.reusable_array_data().positions.capacity(), 0);
    assert_eq!(c.reusable_indices().capacity(), 0);
    // And the list still draws its triangle.
    c.gl_clear(gl::COLOR_BUFFER_BIT);
    c.gl_call_list(1);
    let image = c.framebuffer().read_rgba8(0, 0, 16, 16);
    assert!(image.chunks(4).any(|p| p == [255, 0, 0, 255]), "the listed triangle is drawn");
}

