//! MatrixStack limits (Mesa: 32 modelview, 32 projection, 10 texture matrices) and round trips.

use glimmer_state::matrix_builders::translate;
use glimmer_state::*;
use proptest::prelude::*;

#[test]
fn modelview_overflows_at_32_and_underflows_at_1() {
    let mut s = MatrixStack::for_mode(MatrixMode::Modelview);
    s.load(translate(1.0, 2.0, 3.0));
    for depth in 2..=32 {
        assert_eq!(s.push(), Ok(()), "push to depth {depth}");
        assert_eq!(s.depth(), depth);
    }
    // The 32nd push would make 33 matrices: STACK_OVERFLOW, and nothing changes.
    let before = s.clone();
    assert_eq!(s.push(), Err(GlError::StackOverflow));
    assert_eq!(s, before);
    assert_eq!(s.depth(), 32);
    for depth in (1..32).rev() {
        assert_eq!(s.pop(), Ok(()));
        assert_eq!(s.depth(), depth);
    }
    let before = s.clone();
    assert_eq!(s.pop(), Err(GlError::StackUnderflow), "the last matrix cannot be popped");
    assert_eq!(s, before);
    assert_eq!(*s.top(), translate(1.0, 2.0, 3.0));
}

#[test]
fn texture_stack_holds_10() {
    let mut s = MatrixStack::for_mode(MatrixMode::Texture);
    for _ in 1..10 {
        s.push().unwrap();
    }
    assert_eq!(s.push(), Err(GlError::StackOverflow));
    assert_eq!(s.depth(), 10);
}

#[test]
fn push_copies_the_top_and_pop_restores_it() {
    let mut s = MatrixStack::for_mode(MatrixMode::Projection);
    s.translate(1.0, 2.0, 3.0);
    s.push().unwrap();
    assert_eq!(*s.top(), translate(1.0, 2.0, 3.0), "the pushed copy equals the old top");
    s.rotate(30.0, 0.0, 1.0, 0.0);
    s.scale(2.0, 2.0, 2.0);
    assert_ne!(*s.top(), translate(1.0, 2.0, 3.0));
    s.pop().unwrap();
    assert_eq!(*s.top(), translate(1.0, 2.0, 3.0));
}

#[derive(Clone, Debug)]
enum Op {
    Push,
    Pop,
    Mult([f32; 16]),
    Translate(f32, f32, f32),
    Rotate(f32, f32, f32, f32),
}

fn op() -> impl Strategy<Value = Op> {
    prop_oneof![
        Just(Op::Push),
        Just(Op::Pop),
        prop::array::uniform16(-4.0f32..4.0).prop_map(Op::Mult),
        (-10.0f32..10.0, -10.0f32..10.0, -10.0f32..10.0).prop_map(|(x, y, z)| Op::Translate(x, y, z)),
        (-360.0f32..360.0, -1.0f32..1.0, -1.0f32..1.0, -1.0f32..1.0).prop_map(|(a, x, y, z)| Op::Rotate(a, x, y, z)),
    ]
}

proptest! {
    /// Random sequences of push, multiply and pop: each pop restores exactly the matrix that was
    /// current at the matching push (checked against a model stack of saved matrices).
    #[test]
    fn push_pop_round_trips(ops in prop::collection::vec(op(), 0..120)) {
        let mut s = MatrixStack::for_mode(MatrixMode::Modelview);
        let mut saved: Vec<Mat4> = Vec::new();
        for op in ops {
            match op {
                Op::Push => {
                    let r = s.push();
                    if saved.len() + 1 < 32 {
                        prop_assert_eq!(r, Ok(()));
                        saved.push(*s.top());
                    } else {
                        prop_assert_eq!(r, Err(GlError::StackOverflow));
                    }
                }
                Op::Pop => {
                    let r = s.pop();
                    match saved.pop() {
                        Some(m) => {
                            prop_assert_eq!(r, Ok(()));
                            prop_assert_eq!(s.top().to_cols_array().map(f32::to_bits), m.to_cols_array().map(f32::to_bits));
                        }
                        None => prop_assert_eq!(r, Err(GlError::StackUnderflow)),
                    }
                }
                Op::Mult(m) => s.multiply(Mat4::from_cols_array(&m)),
                Op::Translate(x, y, z) => s.translate(x, y, z),
                Op::Rotate(a, x, y, z) => s.rotate(a, x, y, z),
            }
            prop_assert_eq!(s.depth(), saved.len() + 1);
        }
    }
}
