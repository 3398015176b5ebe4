fn main() {
    use solitary::param::Parameterization;
    let c = solitary::coefficients::compute(Parameterization::Paper, 6, |_, _| {}).unwrap();
    let t = std::time::Instant::now();
    let v = solitary::numeric::validate::validate(&c, 1.5, &[0,1,2,3,4], Some((solitary::numeric::chain::ChainConfig::default(), 50))).unwrap();
    eprintln!("{:?}", t.elapsed());
    println!("{}", serde_json::to_string_pretty(&v).unwrap());
    let ns: Vec<f64> = solitary::numeric::validate::SWEEP_E.iter().map(|e| Parameterization::Paper.n_of_e(*e)).collect();
    let s = solitary::numeric::validate::sweep(&c, &ns, &[0,1,2,3,4]).unwrap();
    for r in &s.rows { println!("K={} slope {:.3} expected {} {:?}", r.order, r.fitted_slope, r.expected_slope, r.errors); }
}
