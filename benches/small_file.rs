//! Fixed per-file costs on a small file: a 19-value EULUMDAT file (one plane,
//! γ every 10°, as converted from a closed-form downlight), parsed, then its
//! core metrics and its `Summary`; next to the floor of reading 19 numbers
//! with `str::parse` from a plain array of tokens.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use gonio::format::{self, WriteOptions, ldt};
use gonio::metrics;
use gonio::model::Format;
use gonio::summary::Summary;
use gonio::synth::{Layout, from_fn};

fn file() -> Vec<u8> {
    let g: Vec<f64> = (0..19).map(|k| 10.0 * f64::from(k)).collect();
    let p = from_fn(&Layout::new(g, vec![0.0]), |_, g| {
        let c = g.to_radians().cos();
        ((800.0 * c.max(0.0).powi(2) + 20.0) * 10.0).round() / 10.0
    })
    .expect("table");
    let (bytes, _) = format::to_bytes(&p, Format::Ldt, &WriteOptions::default()).expect("converts");
    bytes
}

fn bench(c: &mut Criterion) {
    let bytes = file();
    let p = ldt::parse(&bytes).expect("parses");
    assert_eq!(p.values().len(), 19);
    let tokens: Vec<String> = p.values().iter().map(|v| v.to_string()).collect();
    let mut g = c.benchmark_group("small_file_19_values");
    g.bench_function("floor: str::parse of 19 tokens", |b| {
        b.iter(|| {
            black_box(&tokens)
                .iter()
                .map(|t| t.parse::<f64>().unwrap_or(0.0))
                .sum::<f64>()
        })
    });
    g.bench_function("parse", |b| b.iter(|| ldt::parse(black_box(&bytes))));
    g.bench_function("parse + core metrics", |b| {
        b.iter(|| {
            let p = ldt::parse(black_box(&bytes)).expect("parses");
            let t = metrics::total_lumens(&p);
            (
                t,
                metrics::lor(&p),
                metrics::beam_angles(&p),
                metrics::cie_flux_code(&p),
            )
        })
    });
    // Every figure of the table a data sheet prints (total, LOR, DLOR/ULOR,
    // DFF, beam and field angles, CIE flux code, peak and its direction),
    // without the ratings that need a sampler.
    g.bench_function("parse + Figures::of", |b| {
        b.iter(|| {
            let p = ldt::parse(black_box(&bytes)).expect("parses");
            gonio::summary::Figures::of(&p)
        })
    });
    g.bench_function("parse + Summary::of", |b| {
        b.iter(|| {
            let p = ldt::parse(black_box(&bytes)).expect("parses");
            Summary::of(&p)
        })
    });
    // Where Summary's time goes.
    g.bench_function("Summary::of", |b| b.iter(|| Summary::of(black_box(&p))));
    g.bench_function("part: Sampler::new", |b| {
        b.iter(|| gonio::Sampler::new(black_box(&p)))
    });
    g.bench_function("part: warnings_of", |b| {
        b.iter(|| gonio::summary::warnings_of(black_box(&p)))
    });
    let sampler = gonio::Sampler::new(&p);
    g.bench_function("part: rating::ugr::ugr_4h8h", |b| {
        b.iter(|| gonio::rating::ugr::ugr_4h8h(black_box(&p)))
    });
    g.bench_function("part: rating::cu::cu_table", |b| {
        b.iter(|| gonio::rating::cu::cu_table(black_box(&p)))
    });
    g.bench_function("part: rating::spacing", |b| {
        b.iter(|| gonio::rating::spacing::spacing_criterion_of(black_box(&sampler)))
    });
    g.bench_function("part: rating::direct_ratios", |b| {
        b.iter(|| gonio::metrics::direct_ratios(black_box(&p)))
    });
    g.bench_function("part: rating::roadway_class", |b| {
        b.iter(|| gonio::rating::roadway::roadway_class(black_box(&p)))
    });
    g.bench_function("part: zonal_lumens", |b| {
        b.iter(|| metrics::zonal_lumens(black_box(&p)))
    });
    g.bench_function("part: total_lumens", |b| {
        b.iter(|| metrics::total_lumens(black_box(&p)))
    });
    g.bench_function("part: beam_angles", |b| {
        b.iter(|| metrics::beam_angles(black_box(&p)))
    });
    g.bench_function("part: cie_flux_code", |b| {
        b.iter(|| metrics::cie_flux_code(black_box(&p)))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
