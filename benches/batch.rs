//! Speed of `rprpr fk --batch` without the process around it: 100,000 JSON Lines requests
//! parsed, solved (on every core) and written to memory. Run with `cargo bench --bench batch`.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use rprpr::model::Design;
use std::hint::black_box;

/// Requests spread over the paper design's interesting region, a third naming the design.
fn requests(n: usize) -> Vec<u8> {
    let mut text = String::new();
    for (i, (l1, l2)) in rprpr::model::stress::spread(n).into_iter().enumerate() {
        if i % 3 == 0 {
            text +=
                &format!("{{\"design\": [0.4, -0.2, 0.6, 0.5], \"l1\": {l1:?}, \"l2\": {l2:?}}}\n");
        } else {
            text += &format!("{{\"l1\": {l1:?}, \"l2\": {l2:?}}}\n");
        }
    }
    text.into_bytes()
}

fn fk_batch(c: &mut Criterion) {
    let n = 100_000;
    let input = requests(n);
    let design = Design::default();
    let mut group = c.benchmark_group("fk_batch");
    group.throughput(Throughput::Elements(n as u64));
    group.sample_size(20);
    let mut output = Vec::with_capacity(n * 1024);
    group.bench_function("lines_100000", |b| {
        b.iter(|| {
            output.clear();
            rprpr::cli::fk_lines(
                &design,
                black_box(input.as_slice()),
                &mut output,
                rprpr::cli::Answers::JsonLines,
                rprpr::cli::Source::NeverWaits,
            )
            .map_err(|e| e.0)
            .expect("every line is good");
            black_box(output.len())
        })
    });
    group.finish();
}

criterion_group!(benches, fk_batch);
criterion_main!(benches);
