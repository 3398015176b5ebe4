use super::*;

#[test]
#[ignore]
fn explore() {
    for n in [3.0, 2.0, 1.5] {
        let w = solve(n).unwrap();
        for (step, max_step) in [(1.0, 1.0 / 16.0), (1.0, 1.0 / 32.0), (1.0, 1.0 / 64.0), (0.5, 1.0 / 64.0)] {
            let t0 = std::time::Instant::now();
            let r = w.leading_edge(&EdgeOptions { depth: Depth::LnVelocity(-60.0), step, max_step, ..EdgeOptions::default() });
            let el = t0.elapsed();
            match r {
                Ok(e) => {
                    println!(
                        "n={n} step {step} max {max_step} nodes={} grid={} sweeps={} overlap={:?} time={:?} ",
                        e.t.len(), e.grid_nodes, e.sweeps, e.overlap, el
                    );
                }
                Err(err) => println!("{err}"),
            }
        }
    }
}
