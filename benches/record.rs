//! Speed of the animation writers on CPU-made frames (no GPU): the GIF quantizer on a frame
//! like the views' (flat areas, anti-aliased edges, a shaded ball), and whole GIF and animated
//! PNG frames. Run with `cargo bench --bench record`. The end-to-end figure, rendering
//! included, is `rprpr record --json`.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use rprpr::record::{self, Format, quantize};
use std::hint::black_box;

const W: u32 = 1280;
const H: u32 = 720;

/// A 1280 x 720 RGBA frame: a dark background, a flat "R4" block, a soft-edged disc whose
/// position moves with `k`, and a shaded ball (thousands of distinct colours).
fn frame(k: u32) -> Vec<u8> {
    let mut out = vec![0u8; (W * H * 4) as usize];
    let (cx, cy) = (300.0 + 4.0 * k as f32, 360.0);
    for y in 0..H {
        for x in 0..W {
            let i = ((y * W + x) * 4) as usize;
            let mut c = [20.0f32, 24.0, 32.0];
            if (400..900).contains(&x) && (100..600).contains(&y) {
                c = [58.0, 123.0, 213.0];
            }
            let d = ((x as f32 - cx).powi(2) + (y as f32 - cy).powi(2)).sqrt();
            let edge = (40.0 - d).clamp(0.0, 1.0);
            c = [0, 1, 2].map(|j| c[j] * (1.0 - edge) + [230.0, 159.0, 0.0][j] * edge);
            let b = ((x as f32 - 1000.0).powi(2) + (y as f32 - 300.0).powi(2)).sqrt();
            if b < 80.0 {
                let shade = 1.0 - b / 80.0;
                c = [86.0 + 150.0 * shade, 180.0 * shade + 40.0, 233.0 * shade];
            }
            out[i..i + 4].copy_from_slice(&[c[0] as u8, c[1] as u8, c[2] as u8, 255]);
        }
    }
    out
}

fn writers(c: &mut Criterion) {
    let f = frame(0);
    let rgb: Vec<[u8; 3]> = f.chunks_exact(4).map(|p| [p[0], p[1], p[2]]).collect();
    let mut group = c.benchmark_group("record");
    group.sample_size(10);
    group.throughput(Throughput::Elements((W * H) as u64));
    group.bench_function("quantize_1280x720", |b| {
        b.iter(|| black_box(quantize::indexed(black_box(&rgb))))
    });
    let frames: Vec<Vec<u8>> = (0..10).map(frame).collect();
    let dir = std::env::temp_dir().join(format!("rprpr-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    group.throughput(Throughput::Elements(frames.len() as u64));
    for (name, format) in [("gif", Format::Gif), ("png", Format::Apng)] {
        let path = dir.join(format!("bench.{name}"));
        group.bench_function(format!("{name}_10_frames_1280x720"), |b| {
            b.iter(|| {
                let mut sink = record::open(&path, format, W, H, 30, frames.len()).unwrap();
                for f in &frames {
                    sink.push(f).unwrap();
                }
                black_box(sink.finish().unwrap())
            })
        });
    }
    group.finish();
    let _ = std::fs::remove_dir_all(&dir);
}

criterion_group!(benches, writers);
criterion_main!(benches);
