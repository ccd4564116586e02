//! `cargo bench`: one coupled solve (K(Ω) assembly, eigen solve, normalization) at Ω = 30.

use tandem::solver::{self, Parameters};
use tandem::{Helicopter, presets};

fn main() {
    divan::main();
}

#[divan::bench]
fn one_solve(bencher: divan::Bencher) {
    let helicopter = match Helicopter::from_toml(presets::TN3849.toml) {
        Ok(h) => h,
        Err(e) => panic!("the shipped preset must load: {e}"),
    };
    let parameters = Parameters::of(&helicopter);
    bencher.bench(|| solver::solve(divan::black_box(&helicopter), divan::black_box(&parameters)));
}
