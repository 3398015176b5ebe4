use super::*;

#[test]
#[ignore]
fn explore() {
    let w = solve(1.5).unwrap();
    for _ in 0..1 {
        let t0 = std::time::Instant::now();
        let e = w.leading_edge(&EdgeOptions { step: 2.0, ..EdgeOptions::default() }).unwrap();
        println!("n=1.5 nodes={} grid={} sweeps={} time={:?}", e.t.len(), e.grid_nodes, e.sweeps, t0.elapsed());
    }
}
