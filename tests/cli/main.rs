//! End-to-end tests of the `gonio` command line (the contract in
//! ARCHITECTURE.md, "Command line"): the real binary, run in a temporary
//! folder, its output parsed and checked against closed-form answers.
//!
//! One test binary, one module per command (or per behaviour that spans
//! commands); the helpers they share are in `support`.
#![cfg(feature = "cli")]

#[path = "../common/mod.rs"]
mod common;
mod support;

mod batch;
mod bug;
mod compare;
mod convert;
mod corpus;
mod cu;
mod errors;
mod frames;
mod glare;
mod grid;
mod help;
mod info;
mod map;
mod plot;
mod road;
mod safety;
mod sample;
mod scene;
mod synth;
mod ugr;
mod units;
mod unix;
mod validate;
