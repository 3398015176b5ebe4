use super::*;

#[test]
#[ignore]
fn scratch_explore() {
    let config = ChainConfig::default();
    let t = std::time::Instant::now();
    let run = simulate(&config, &Observe::default()).unwrap();
    eprintln!("elapsed {:?}", t.elapsed());
    eprintln!("final_time {} energy {:e} drift {:e} momentum {:e}", run.final_time, run.energy_error, run.max_energy_drift, run.momentum_error);
    eprintln!("stats {:?}", run.stats);
    eprintln!("delay {:?}", run.delay);
    eprintln!("v: {:?}", &run.final_velocities[..5]);
    eprintln!("v: {:?}", &run.final_velocities[30..70]);
    eprintln!("v: {:?}", &run.final_velocities[95..]);
    eprintln!("peaks {:?}", &run.peak_times[..5]);
    let tp = run.peak_times[74].unwrap();
    let run2 = simulate(&config, &Observe { snapshot_times: vec![tp], ..Observe::default() }).unwrap();
    let s = &run2.snapshots[0];
    eprintln!("crest {} ", s.crest);
    for k in 0..14 { eprintln!("ahead {k}: {:e}", s.velocities[s.crest - 1 + k] / s.velocities[s.crest - 1]); }
}

#[test]
#[ignore]
fn scratch_perf() {
    let config = ChainConfig::default();
    for _ in 0..200 {
        let t = std::time::Instant::now();
        let run = simulate(&config, &Observe::default()).unwrap();
        if std::env::var("SHOW").is_ok() { eprintln!("elapsed {:?} steps {} e {:e}", t.elapsed(), run.stats.steps, run.energy_error); }
    }
}

#[test]
#[ignore]
fn scratch_subnormal() {
    use crate::numeric::integrator::{Dop853, Options, Advance};
    let mut chain = model::Chain::new(100, 1.5);
    let y0 = chain.initial_state(1.0);
    let mut solver = Dop853::new(&mut chain, 0.0, &y0, Options { rtol: 1e-13, atol: 1e-13, ..Options::default() }).unwrap();
    let mut sub = 0usize; let mut steps = 0; let mut nonzero = 0usize;
    while solver.t() < 60.0 {
        let o = solver.advance(&mut chain, 60.0).unwrap();
        steps += 1;
        sub += solver.state().iter().filter(|v| v.is_subnormal()).count();
        sub += solver.derivative().iter().filter(|v| v.is_subnormal()).count();
        nonzero += solver.state().iter().filter(|v| **v != 0.0).count();
        if o == Advance::Stopped { for h in solver.events().to_vec() { if let model::Watch::Contact(c) = chain.watch(h.index) { chain.toggle(c); } } solver.system_changed(&mut chain).unwrap(); }
    }
    eprintln!("steps {steps} subnormals {sub} nonzero/step {}", nonzero / steps);
}

#[test]
#[ignore]
fn scratch_ftz() {
    unsafe {
        let mut csr: u32 = 0;
        std::arch::asm!("stmxcsr [{}]", in(reg) &mut csr);
        csr |= 0x8040;
        std::arch::asm!("ldmxcsr [{}]", in(reg) &csr);
    }
    let config = ChainConfig::default();
    let t = std::time::Instant::now();
    for _ in 0..20 {
        simulate(&config, &Observe::default()).unwrap();
    }
    eprintln!("ftz per run {:?}", t.elapsed() / 20);
}
