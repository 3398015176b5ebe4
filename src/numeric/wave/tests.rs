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

#[test]
#[ignore]
fn explore_spectrum() {
    for &(n, hl) in &[(1.01, 45.0), (1.1, 16.0), (1.5, 8.0), (2.0, 7.0), (3.0, 6.0), (4.0, 6.0)] {
        let opts = Options { per_half_delay: Some(32), half_length: Some(hl), ..Options::default() };
        let w = solve_with(n, &opts).unwrap();
        let g = w.discretization().grid;
        let mut sp = Spectral::new(&g);
        let v = &w.profile().v;
        let half: Vec<f64> = v[g.points / 2..].to_vec();
        let a = sp.cosine_coefficients(&half);
        let k = sp.wavenumbers().to_vec();
        let mut line = format!("n={n} N={} ", g.points);
        let mut kk = 0.0;
        let mut j = 0;
        while j < a.len() {
            if k[j] >= kk {
                line += &format!("k{:.0}:{:.1} ", k[j], (a[j].abs() / a[0]).log10());
                kk += 5.0;
            }
            j += 1;
        }
        println!("{line}");
        // log v in tails
        let mut tl = String::new();
        for i in (0..half.len()).step_by(64) {
            tl += &format!("t{:.0}:{:.1} ", g.time(i), half[i].abs().log10());
        }
        println!("   {tl}");
    }
}

#[test]
#[ignore]
fn explore_tails() {
    for &n in &[1.01, 1.03, 1.1, 1.3, 1.5, 2.0, 2.5, 3.0, 4.0, 6.0, 10.0] {
        let m0 = grid::per_half_delay_for(n);
        for &m in &[m0, 2 * m0, 4 * m0] {
            let opts = Options { per_half_delay: Some(m), half_length: Some(grid::half_length_for(n)), ..Options::default() };
            match solve_with(n, &opts) {
                Ok(w) => {
                    let d = w.discretization();
                    println!("n={n} m={m} N={} it={} fp={:.1e} eq={:.1e} dom={:.1e} spec={:.1e} peak={:.16}", d.grid.points, w.iterations(), w.residual().fixed_point, w.residual().equation, d.domain_tail, d.spectral_tail, w.peak_velocity());
                }
                Err(e) => println!("n={n} m={m} err {e}"),
            }
        }
    }
}

#[test]
#[ignore]
fn explore_kneed() {
    for &n in &[1.01, 1.03, 1.1, 1.3, 1.5, 2.0, 2.5, 3.0, 4.0, 6.0, 10.0, 20.0] {
        let m = 8 * grid::per_half_delay_for(n);
        let opts = Options { per_half_delay: Some(m), half_length: Some(grid::half_length_for(n)), ..Options::default() };
        let w = solve_with(n, &opts).unwrap();
        let g = w.discretization().grid;
        let mut sp = Spectral::new(&g);
        let mut j0 = 0;
        // centred compression r: rebuild from compression (R(t)=r(t+1/2))
        let half: Vec<f64> = (0..=g.points/2).map(|j| w.compression_at(g.time(j) - 0.5).max(0.0).powf(n)).collect();
        let a = sp.cosine_coefficients(&half);
        for (j, c) in a.iter().enumerate() { if c.abs() > 1e-16 * half[0] { j0 = j; } }
        let k = sp.wavenumbers()[j0];
        println!("n={n} kneed={k:.1} ratio_ln={:.1} e={:.3} ratio_e={:.1}  ratio_n={:.2}", k / n.ln(), grid::e_squared(n).sqrt(), k/ grid::e_squared(n).sqrt(), k/n);
    }
}

#[test]
#[ignore]
fn explore_extremes() {
    for &n in &[1.0001, 1.001, 1.003, 15.0, 30.0, 50.0, 100.0, 1000.0] {
        let t0 = std::time::Instant::now();
        match solve(n) {
            Ok(w) => {
                let d = w.discretization();
                println!("n={n} m={} N={} L={:.1} it={} fp={:.1e} eq={:.1e} vir={:.1e} dom={:.1e} spec={:.1e} regrids={} peak={:.16} el={:?}", d.grid.per_half_delay, d.grid.points, d.grid.length, w.iterations(), w.residual().fixed_point, w.residual().equation, w.virial().relative_error, d.domain_tail, d.spectral_tail, d.regrids, w.peak_velocity(), t0.elapsed());
            }
            Err(e) => println!("n={n} err {e} {:?}", t0.elapsed()),
        }
    }
}
