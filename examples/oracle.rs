use num_traits::Zero;
fn main() {
    let k: usize = std::env::args().nth(1).map(|s| s.parse().unwrap()).unwrap_or(4);
    let c = solitary::coefficients::compute(solitary::param::Parameterization::Paper, k, |_, _| {}).unwrap();
    let mut w = vec![c.w0.coeffs()];
    w.extend(c.v.iter().map(|p| p.coeffs()));
    let order = 2 * k + 6;
    let n = solitary::param::Parameterization::Paper.n_coefficients(order);
    let t = std::time::Instant::now();
    let res = solitary::verify::oracle::residual(&w, &n, order);
    eprintln!("oracle {:?}", t.elapsed());
    for (i, r) in res.iter().enumerate() {
        println!("e^{i}: {}", if r.iter().all(|x| x.is_zero()) { "0".to_string() } else { format!("nonzero deg {}", r.len() - 1) });
    }
}
