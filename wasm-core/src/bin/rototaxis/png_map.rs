//! A phase diagram as a PNG: one pixel per cell, R_int upwards, φ_int to the right.

use std::fs::File;
use std::io::BufWriter;

/// The paper's colours: confined blue, escaped yellow; failed cells red.
pub const COLOURS: [[u8; 3]; 3] = [[33, 102, 172], [250, 210, 40], [200, 30, 30]];

pub fn write(path: &str, nx: u32, ny: u32, codes: &[u8]) -> Result<(), String> {
    let file = File::create(path).map_err(|e| e.to_string())?;
    let mut enc = png::Encoder::new(BufWriter::new(file), nx, ny);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    let mut data = Vec::with_capacity((nx * ny * 3) as usize);
    // image row 0 is the top: the largest R_int
    for row in (0..ny).rev() {
        for col in 0..nx {
            let c = codes[(row * nx + col) as usize].min(2) as usize;
            data.extend_from_slice(&COLOURS[c]);
        }
    }
    let mut w = enc.write_header().map_err(|e| e.to_string())?;
    w.write_image_data(&data).map_err(|e| e.to_string())
}
