fn main() {
    let t = solitary::numeric::tail::tail(1.5, Some((solitary::numeric::chain::ChainConfig::default(), 50, 12.0))).unwrap();
    println!("pred {:.4} wave {:.4} ({:?}, vmin {:e}) sim {:?}", t.predicted_slope, t.wave.fitted_slope, t.wave.fit_range, t.wave.smallest_velocity, t.simulation.as_ref().map(|s| (s.fitted_slope, s.fit_range, s.smallest_velocity)));
    let s = t.simulation.unwrap();
    for i in (0..s.t.len()).step_by(20) { println!("{:.2} {:.4}", s.t[i], s.log_log[i]); }
}
