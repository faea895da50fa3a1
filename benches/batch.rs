//! ns per direction of the batch lookups (`Sampler::intensity_batch`,
//! `BakedSampler::intensity_batch`, AoS and SoA) over 4096 precomputed
//! random directions, next to their floors: the same loop over plain arrays
//! (a bilinear fetch from a plain f32 grid at precomputed coordinates, and the
//! libm trigonometry a type C lookup needs). Criterion reports the time per
//! batch of 4096; divide by 4096 for ns per direction.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::Vec3;
use gonio::Sampler;
use gonio::sample::{BakedSampler, DEFAULT_BAKED_SIZE};
use std::hint::black_box;

mod common;
use common::{range, table};

const N: usize = 4096;

fn bench(c: &mut Criterion) {
    let s: Vec<f32> = common::stream(3 * N)
        .into_iter()
        .map(|v| v as f32)
        .collect();
    let dirs: Vec<Vec3> = s
        .chunks_exact(3)
        .map(|d| Vec3::new(d[0], d[1], d[2]))
        .collect();
    let (xs, ys, zs): (Vec<f32>, Vec<f32>, Vec<f32>) = (
        dirs.iter().map(|d| d.x).collect(),
        dirs.iter().map(|d| d.y).collect(),
        dirs.iter().map(|d| d.z).collect(),
    );
    let mut out = vec![0.0f32; N];
    let tables = [
        ("19x1 rotational", table(vec![0.0], range(0.0, 180.0, 19))),
        (
            "37x73 half",
            table(range(0.0, 180.0, 37), range(0.0, 180.0, 73)),
        ),
        (
            "181x361 full",
            table(range(0.0, 360.0, 361), range(0.0, 180.0, 181)),
        ),
    ];
    let mut g = c.benchmark_group("batch");
    g.throughput(Throughput::Elements(N as u64));
    // Floor 1: a bilinear fetch from a plain (N+1)² f32 grid at precomputed
    // fractional coordinates: the memory and arithmetic of any lookup.
    let n = DEFAULT_BAKED_SIZE;
    let grid: Vec<f32> = (0..(n + 1) * (n + 1)).map(|k| (k % 977) as f32).collect();
    let coords: Vec<(f32, f32)> = dirs
        .iter()
        .map(|d| {
            (
                (d.x + 1.0) * 0.5 * (n as f32 - 1.0),
                (d.y + 1.0) * 0.5 * (n as f32 - 1.0),
            )
        })
        .collect();
    g.bench_function("floor: plain bilinear", |b| {
        b.iter(|| {
            for (o, &(fu, fv)) in out.iter_mut().zip(black_box(&coords)) {
                let (i, j) = (fu as usize, fv as usize);
                let (tu, tv) = (fu - i as f32, fv - j as f32);
                let k = j * (n + 1) + i;
                let t = &grid[k..k + n + 3];
                let lo = t[0] + tu * (t[1] - t[0]);
                let hi = t[n + 1] + tu * (t[n + 2] - t[n + 1]);
                *o = lo + tv * (hi - lo);
            }
            black_box(&out);
        })
    });
    // Floor 2: the libm trigonometry of a type C direction (γ and C) alone.
    g.bench_function("floor: libm sqrt+acos+atan2", |b| {
        b.iter(|| {
            for (o, d) in out.iter_mut().zip(black_box(&dirs)) {
                let d = d.as_dvec3();
                *o = ((-d.z / d.length()).acos() + d.y.atan2(d.x)) as f32;
            }
            black_box(&out);
        })
    });
    for (name, p) in &tables {
        let sampler = Sampler::new(p);
        g.bench_function(format!("exact scalar loop {name}"), |b| {
            b.iter(|| {
                for (o, &d) in out.iter_mut().zip(black_box(&dirs)) {
                    *o = sampler.intensity_f32(d);
                }
                black_box(&out);
            })
        });
        g.bench_function(format!("exact batch {name}"), |b| {
            b.iter(|| sampler.intensity_batch(black_box(&dirs), &mut out))
        });
        g.bench_function(format!("exact batch soa {name}"), |b| {
            b.iter(|| sampler.intensity_batch_soa(black_box(&xs), &ys, &zs, &mut out))
        });
        let baked = BakedSampler::new(&sampler, DEFAULT_BAKED_SIZE).expect("valid size");
        g.bench_function(format!("baked batch {name}"), |b| {
            b.iter(|| baked.intensity_batch(black_box(&dirs), &mut out))
        });
        g.bench_function(format!("baked batch soa {name}"), |b| {
            b.iter(|| baked.intensity_batch_soa(black_box(&xs), &ys, &zs, &mut out))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
