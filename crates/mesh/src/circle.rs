//! Sine/cosine tables around a circle, computed the way freeglut's `fghCircleTable`
//! does so that every solid of revolution lands on bit-identical vertices.

/// `n + 1` samples of (sin, cos) around a full circle (or a half circle), the last
/// repeating the first (full) or landing exactly on π (half).
///
/// freeglut computes the step in single precision, `angle = k·(float)π / (float)n` with
/// k = 2 (full) or 1 (half), and each sample as `(float)sin((double)(angle·i))`; sample 0
/// is exactly (0, 1). A negative `n` walks the circle clockwise (negative angles); freeglut
/// passes −slices for the sphere, cone and cylinder and −sides for the torus tube.
pub(crate) struct CircleTable {
    pub sin: Vec<f32>,
    pub cos: Vec<f32>,
}

impl CircleTable {
    pub(crate) fn new(n: i64, half_circle: bool) -> CircleTable {
        let size = n.unsigned_abs() as usize;
        let k: f32 = if half_circle { 1.0 } else { 2.0 };
        let divisor = if n == 0 { 1.0 } else { n as f32 };
        let angle = k * std::f32::consts::PI / divisor;

        let mut sin = Vec::with_capacity(size + 1);
        let mut cos = Vec::with_capacity(size + 1);
        sin.push(0.0);
        cos.push(1.0);
        if size == 0 {
            return CircleTable { sin, cos };
        }
        for i in 1..size {
            let a = f64::from(angle * i as f32);
            sin.push(a.sin() as f32);
            cos.push(a.cos() as f32);
        }
        if half_circle {
            sin.push(0.0);
            cos.push(-1.0);
        } else {
            sin.push(0.0);
            cos.push(1.0);
        }
        CircleTable { sin, cos }
    }
}
