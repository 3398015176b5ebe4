use super::*;

#[test]
#[ignore]
fn explore() {
    for &n in &[1.01, 1.1, 1.5, 2.0, 3.0, 4.0] {
        let t0 = std::time::Instant::now();
        let w = solve(n).unwrap();
        let el = t0.elapsed();
        println!(
            "n={n} it={} res={:?} vir={:.2e} peak={} grid={:?} dt={:?} el={el:?}",
            w.iterations(),
            w.residual(),
            w.virial().relative_error,
            w.peak_velocity(),
            w.discretization().grid,
            (w.discretization().domain_tail, w.discretization().spectral_tail, w.discretization().regrids),
        );
    }
}
