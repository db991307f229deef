use glimmer_framebuffer::{Framebuffer, FramebufferError};

#[test]
fn rejects_bad_sizes_before_allocating() {
    assert_eq!(Framebuffer::new(0, 10, 24), Err(FramebufferError::ZeroSize));
    assert_eq!(Framebuffer::new(10, 0, 24), Err(FramebufferError::ZeroSize));
    // 16385 × 16385 × 8 bytes would be 2 GiB: must fail fast, not allocate.
    assert_eq!(
        Framebuffer::new(16385, 16385, 24),
        Err(FramebufferError::TooLarge { width: 16385, height: 16385 })
    );
    assert_eq!(Framebuffer::new(u32::MAX, 1, 24), Err(FramebufferError::TooLarge { width: u32::MAX, height: 1 }));
    assert_eq!(Framebuffer::new(4, 4, 8), Err(FramebufferError::BadDepthBits(8)));
    assert!(FramebufferError::TooLarge { width: 1, height: 2 }.to_string().contains("16384"));
}

#[test]
fn depth_formats() {
    for (bits, max) in [(0, 0), (16, 0xffff), (24, 0xff_ffff), (32, 0xffff_ffff)] {
        let fb = Framebuffer::new(3, 2, bits).unwrap();
        assert_eq!(fb.depth_bits(), bits);
        assert_eq!(fb.depth_max(), max);
        let expected_len = if bits == 0 { 0 } else { 6 };
        assert_eq!(fb.depth().len(), expected_len);
        assert!(fb.depth().iter().all(|&d| d == max), "depth starts at 1.0");
    }
}

/// A 3×2 buffer whose pixel (x, y) is (x, y, 10x+y, 255).
fn numbered() -> Framebuffer {
    let mut fb = Framebuffer::new(3, 2, 0).unwrap();
    for y in 0..2u8 {
        for x in 0..3u8 {
            fb.color_mut()[y as usize * 3 + x as usize] = [x, y, 10 * x + y, 255];
        }
    }
    fb
}

#[test]
fn pixel_uses_window_coordinates() {
    let fb = numbered();
    assert_eq!(fb.pixel(2, 1), [2, 1, 21, 255]);
    assert_eq!(fb.pixel(0, 0), [0, 0, 0, 255]);
    assert_eq!(fb.pixel(3, 0), [0; 4]);
}

#[test]
fn read_rgba8_is_bottom_up_and_zero_outside() {
    let fb = numbered();
    let all = fb.read_rgba8(0, 0, 3, 2);
    assert_eq!(&all[0..4], &[0, 0, 0, 255]); // first bytes: window (0,0)
    assert_eq!(&all[12..16], &[0, 1, 1, 255]); // second row starts at window (0,1)
    // Region from (-1,1) of size 3×2: row 0 = window y 1: [outside, (0,1), (1,1)], row 1 = y 2: outside.
    let r = fb.read_rgba8(-1, 1, 3, 2);
    assert_eq!(r.len(), 24);
    assert_eq!(&r[0..4], &[0, 0, 0, 0]);
    assert_eq!(&r[4..8], &[0, 1, 1, 255]);
    assert_eq!(&r[8..12], &[1, 1, 11, 255]);
    assert!(r[12..].iter().all(|&b| b == 0));
    assert!(fb.read_rgba8(5, 5, 2, 2).iter().all(|&b| b == 0));
}

#[test]
fn top_down_flips_rows() {
    let fb = numbered();
    let img = fb.to_rgba8_top_down();
    assert_eq!(&img[0..4], &[0, 1, 1, 255]); // top-left of the image is window (0, 1)
    assert_eq!(&img[12..16], &[0, 0, 0, 255]);
}

#[test]
fn png_round_trip_and_atomic_write() {
    let fb = numbered();
    let bytes = fb.encode_png();
    let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!((info.width, info.height), (3, 2));
    assert_eq!(&buf[..info.buffer_size()], &fb.to_rgba8_top_down()[..]);

    let dir = std::env::temp_dir().join(format!("glimmer-fb-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("out.png");
    std::fs::write(&path, b"old").unwrap();
    fb.write_png(&path).unwrap();
    assert_eq!(std::fs::read(&path).unwrap(), fb.encode_png());
    // No temporary file left behind.
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
    // Writing into a missing directory fails and leaves nothing.
    assert!(fb.write_png(&dir.join("missing/out.png")).is_err());
    std::fs::remove_dir_all(&dir).unwrap();
}
