fn main() {
    let k: usize = std::env::args().nth(1).map(|s| s.parse().unwrap()).unwrap_or(4);
    let c = solitary::coefficients::compute(solitary::param::Parameterization::Paper, k, |_, _| {}).unwrap();
    for kk in [0, 1, 2, k] {
        let t = std::time::Instant::now();
        let r = solitary::verify::residual::residual_scaling(&c, kk, &solitary::verify::residual::default_es(kk));
        println!("K={kk} slope {:.3} expected {} bits {} pts {} {:?} ({:?})", r.fitted_slope, r.expected_slope, r.precision_bits, r.quadrature_points, r.samples.iter().map(|s| (s.e, s.max_residual)).collect::<Vec<_>>(), t.elapsed());
    }
}
