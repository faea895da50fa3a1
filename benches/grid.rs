//! Grid illuminance throughput: a 1000 × 1000 horizontal grid with one and with
//! ten luminaires. Goals on the 2-core reference machine: ≤ 12 ms and ≤ 100 ms
//! (issue 19), next to the floor of the same loop with a constant intensity.
//!
//! The distribution is a real `Sampler` over a full-sphere 73 × 37 table
//! (5° steps, slightly asymmetric in C so the C lookup matters), i.e. the
//! lookup `gonio grid` and `gonio scene` pay per point and luminaire.

use std::hint::black_box;
use std::sync::Arc;

use criterion::{Criterion, criterion_group, criterion_main};
use glam::DVec3;
use gonio::Sampler;
use gonio::geometry::Pose;
use gonio::illuminance::{AxisRange, Luminaire, Plane, illuminance_on_plane_into};
use gonio::synth::{HorizontalRange, Layout, from_fn};

fn table() -> Arc<Sampler> {
    let layout = Layout::uniform(5.0, HorizontalRange::FullOpen, 5.0).expect("valid layout");
    let p = from_fn(&layout, |c, g| {
        let cos_g = g.to_radians().cos();
        if cos_g > 0.0 {
            1000.0 * cos_g.powi(4) * (1.0 + 0.2 * c.to_radians().cos())
        } else {
            0.0
        }
    })
    .expect("valid table");
    Arc::new(Sampler::new(&p))
}

fn grid(c: &mut Criterion) {
    let plane = Plane::horizontal(
        AxisRange::new(-10.0, 10.0, 1000),
        AxisRange::new(-10.0, 10.0, 1000),
        0.0,
    )
    .expect("valid plane");
    let mut out = vec![0.0; plane.len()];
    let sampler = table();
    let one = [Luminaire::new(
        sampler.clone(),
        Pose::at(DVec3::new(0.0, 0.0, 3.0)),
    )];
    let ten: Vec<_> = (0..10)
        .map(|k| {
            let pose = Pose::new(
                DVec3::new(-9.0 + 2.0 * k as f64, 0.5 * k as f64, 3.0),
                36.0 * k as f64,
                0.0,
            );
            Luminaire::new(sampler.clone(), pose)
        })
        .collect();
    // The floor: the same grid loop (geometry, cosine, inverse square, the
    // batch call) with a constant distribution in place of the table lookup.
    let flat = |_: DVec3| 100.0;
    let one_flat = [Luminaire::new(flat, Pose::at(DVec3::new(0.0, 0.0, 3.0)))];
    let ten_flat: Vec<_> = ten.iter().map(|l| Luminaire::new(flat, l.pose)).collect();
    let mut group = c.benchmark_group("grid_1000x1000");
    group.sample_size(20);
    group.bench_function("floor: 1 constant luminaire", |b| {
        b.iter(|| {
            illuminance_on_plane_into(black_box(&one_flat), black_box(&plane), &mut out)
                .expect("sized")
        });
    });
    group.bench_function("floor: 10 constant luminaires", |b| {
        b.iter(|| {
            illuminance_on_plane_into(black_box(&ten_flat), black_box(&plane), &mut out)
                .expect("sized")
        });
    });
    group.bench_function("1 luminaire", |b| {
        b.iter(|| {
            illuminance_on_plane_into(black_box(&one), black_box(&plane), &mut out).expect("sized")
        });
    });
    group.bench_function("10 luminaires", |b| {
        b.iter(|| {
            illuminance_on_plane_into(black_box(&ten), black_box(&plane), &mut out).expect("sized")
        });
    });
    group.finish();
}

criterion_group!(benches, grid);
criterion_main!(benches);
