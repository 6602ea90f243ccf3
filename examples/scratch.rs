use apf::planners::{Context, Planner};
fn main() {
    let which: Vec<usize> = std::env::args().skip(1).map(|a| a.parse().unwrap()).collect();
    let planners = [Planner::Traditional, Planner::Improved, Planner::Robust, Planner::Rrt];
    let mut ok = vec![0; planners.len()];
    let mut n = 0;
    let mut times = vec![0.0; planners.len()];
    let mut fails: Vec<Vec<usize>> = vec![vec![]; planners.len()];
    for i in (0..300).filter(|i| which.is_empty() || which.contains(i)) {
        let text = std::fs::read_to_string(format!("scenarios/barn/world_{i}.json")).unwrap();
        let s = apf::Scenario::from_json(&text).unwrap();
        n += 1;
        let ctx = Context::new(&s).unwrap();
        for (k, p) in planners.iter().enumerate() {
            let t = std::time::Instant::now();
            // avoid yardstick cost: run_toggles for APF, rrt via run
            let r = match p { Planner::Rrt => apf::planners::rrt::rrt_in(ctx.start, ctx.goal, &ctx.bounds, &ctx.obstacles, &ctx.params, 0).result,
                _ => ctx.run_toggles(p.info().preset).unwrap() };
            times[k] += t.elapsed().as_secs_f64();
            if r.metrics.strict_success { ok[k] += 1 } else { fails[k].push(i); if which.len() > 0 { println!("{i} {:?} {:?} steps {} ev {}", p, r.outcome, r.metrics.steps, r.events.len()); } }
        }
    }
    for (k, p) in planners.iter().enumerate() { println!("{:?}: {}/{} strict, {:.1} ms/world, fails {:?}", p, ok[k], n, 1e3*times[k]/n as f64, &fails[k][..fails[k].len().min(30)]); }
}
