use std::time::Instant;
#[test]
fn explore() {
    let f = solitary::figures::Figures::new();
    let t = Instant::now(); f.chain().unwrap(); eprintln!("chain {:?}", t.elapsed());
    let t = Instant::now(); f.tail().unwrap(); eprintln!("tail {:?}", t.elapsed());
    let t = Instant::now(); f.leading_edge().unwrap(); eprintln!("edge {:?}", t.elapsed());
    let t = Instant::now(); f.coefficients().unwrap(); eprintln!("coef {:?}", t.elapsed());
    let t = Instant::now(); f.truncation().unwrap(); eprintln!("trunc {:?}", t.elapsed());
    let t = Instant::now(); f.growth().unwrap(); eprintln!("growth {:?}", t.elapsed());
    for n in 1..=10 {
        let t = Instant::now(); let c = f.chart(n).unwrap(); let t1 = t.elapsed();
        let t = Instant::now(); solitary::plot::render(&c, format!("/tmp/figs/x{n}.png")).unwrap(); let t2 = t.elapsed();
        let t = Instant::now(); solitary::plot::render(&c, format!("/tmp/figs/x{n}.svg")).unwrap(); let t3 = t.elapsed();
        eprintln!("fig {n}: chart {t1:?} png {t2:?} svg {t3:?}");
    }
    let t = Instant::now();
    let (paths, _) = solitary::figures::Figures::new().write_all_with_notes("/tmp/figs".as_ref()).unwrap();
    eprintln!("{} files in {:?}", paths.len(), t.elapsed());
}
