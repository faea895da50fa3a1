//! ns per `Sampler::intensity` (bilinear and smooth) and per
//! `Sampler::sample_direction`, and per `BakedSampler::intensity_f32`, on a small
//! and a large table built from a closed-form distribution; random
//! directions are precomputed.

use criterion::{Criterion, criterion_group, criterion_main};
use glam::DVec3;
use gonio::Sampler;
use gonio::sample::Interpolation;
use std::hint::black_box;

mod common;
use common::{range, table};

/// A fixed stream of directions (not normalised), from [`common::stream`].
fn directions(n: usize) -> Vec<DVec3> {
    common::stream(3 * n)
        .chunks_exact(3)
        .map(|d| DVec3::new(d[0], d[1], d[2]))
        .collect()
}

fn bench(c: &mut Criterion) {
    let dirs = directions(4096);
    let tables = [
        ("19x1 rotational", table(vec![0.0], range(0.0, 180.0, 19))),
        (
            "37x5 quadrant",
            table(range(0.0, 90.0, 5), range(0.0, 180.0, 37)),
        ),
        (
            "181x361 full",
            table(range(0.0, 360.0, 361), range(0.0, 180.0, 181)),
        ),
    ];
    let mut g = c.benchmark_group("intensity");
    // The harness alone: fetch a direction, return a number.
    let mut k = 0;
    g.bench_function("floor: harness", |b| {
        b.iter(|| {
            k = (k + 1) & 4095;
            black_box(black_box(&dirs)[k].x)
        })
    });
    // The floor: the libm trigonometry a type C lookup would need.
    let mut k = 0;
    g.bench_function("floor: sqrt+acos+atan2", |b| {
        b.iter(|| {
            k = (k + 1) & 4095;
            let d = black_box(&dirs)[k];
            black_box((-d.z / d.length()).acos() + d.y.atan2(d.x))
        })
    });
    for (name, p) in &tables {
        for mode in [Interpolation::Bilinear, Interpolation::Smooth] {
            let s = Sampler::with_interpolation(p, mode);
            let mut k = 0;
            g.bench_function(format!("{name} {mode:?}"), |b| {
                b.iter(|| {
                    k = (k + 1) & 4095;
                    black_box(s.intensity(black_box(&dirs)[k]))
                })
            });
        }
    }
    g.finish();
    // The baked octahedral table (f32, N = 512) renderers can use instead.
    let mut g = c.benchmark_group("baked_intensity");
    let dirs32: Vec<glam::Vec3> = dirs.iter().map(|d| d.as_vec3()).collect();
    for (name, p) in &tables {
        let baked =
            gonio::sample::BakedSampler::new(&Sampler::new(p), gonio::sample::DEFAULT_BAKED_SIZE)
                .expect("valid size");
        let mut k = 0;
        g.bench_function(*name, |b| {
            b.iter(|| {
                k = (k + 1) & 4095;
                black_box(baked.intensity_f32(black_box(&dirs32)[k]))
            })
        });
    }
    g.finish();
    let mut g = c.benchmark_group("sample_direction");
    for (name, p) in &tables {
        let s = Sampler::new(p);
        let mut k = 0;
        g.bench_function(*name, |b| {
            b.iter(|| {
                k = (k + 1) & 4095;
                let d = dirs[k];
                black_box(
                    s.sample_direction(black_box(d.x * 0.5 + 0.5), black_box(d.y * 0.5 + 0.5)),
                )
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
