fn main() {
    let k: usize = std::env::args().nth(1).map(|s| s.parse().unwrap()).unwrap_or(4);
    let t = std::time::Instant::now();
    let c = solitary::coefficients::compute(solitary::param::Parameterization::Paper, k, |_, _| {}).unwrap();
    eprintln!("time {:?}", t.elapsed());
    println!("W0 = {:?}", c.w0.coeffs().iter().map(|x| x.to_string()).collect::<Vec<_>>());
    println!("op = {:?}", c.operator.coeffs().iter().map(|p| p.coeffs().iter().map(|x| x.to_string()).collect::<Vec<_>>()).collect::<Vec<_>>());
    println!("rhs = {:?}", c.first_rhs.coeffs().iter().map(|x| x.to_string()).collect::<Vec<_>>());
    for (i, v) in c.v.iter().enumerate().take(5) {
        println!("V{} = {:?}", 2 * i + 2, v.coeffs().iter().map(|x| x.to_string()).collect::<Vec<_>>());
    }
    let last = c.v.last().unwrap();
    println!("last: deg {:?} den bits {} max num bits {}", last.degree(), last.denominator().bits(), last.numerators().iter().map(|x| x.bits()).max().unwrap());
}
