use apf::experiments::looping::looping_scenario;
use apf::planners::{Context, Planner};
use apf::world::Motion;
fn main() {
    let mut shown = 0;
    for i in 1000..1100 {
        let s = looping_scenario(10, i);
        let ctx = Context::new(&s).unwrap();
        let r = ctx.run(Planner::Robust, None, 0).unwrap().result;
        if r.metrics.strict_success {
            continue;
        }
        let m = Motion::of(&s);
        let b = s.bounds_rect();
        let n = r.path.len();
        println!(
            "case {i}: {:?} steps {n} t {:.2} clear {:?}",
            r.outcome,
            r.times.last().unwrap(),
            r.metrics.min_clearance
        );
        for k in n.saturating_sub(6)..n {
            let t = r.times[k];
            let q = r.path[k];
            let mut best = (f64::INFINITY, glam::DVec2::ZERO, glam::DVec2::ZERO);
            for (j, o) in s.obstacles.iter().enumerate() {
                let (c, v) = m.state(j, o, &b, t);
                let d = (c - q).length() - o.radius - s.params.robot_radius;
                if d < best.0 {
                    best = (d, c, v);
                }
            }
            println!("  k {k} t {t:.2} q ({:.2},{:.2}) step {:.3} nearest gap {:.3} disc at ({:.2},{:.2}) v ({:.2},{:.2})", q.x, q.y, if k>0 {r.steps[k-1]} else {0.0}, best.0, best.1.x, best.1.y, best.2.x, best.2.y);
        }
        shown += 1;
        if shown >= 4 {
            break;
        }
    }
}
