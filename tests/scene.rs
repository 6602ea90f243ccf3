//! Ours: the scene under edit (`planners::Scene`, what the page's `World` delegates every edit
//! to). A rejected edit changes nothing; an obstacle's motion stays with it when obstacles are
//! added, replaced or removed; and after any run of edits every planner gives what it gives on
//! the same scene built afresh.

#[cfg(target_family = "wasm")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use apf::geometry::Obstacle;
use apf::planners::{IndexedScene, Planner, Scene, PLANNERS};
use apf::Scenario;
use glam::DVec2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn moving() -> Scenario {
    Scenario::from_json(
        r#"{"bounds": [0,0,20,20], "start": [1,1], "goal": [19,19],
            "obstacles": [{"center": [6,6], "radius": 1},
                {"center": [12,12], "radius": 1,
                 "trajectory": {"keyframes": [[0, 12, 12], [4, 12, 16], [8, 12, 12]], "loop": true}},
                {"center": [15,5], "radius": 0.5}]}"#,
    )
    .expect("a valid moving scene")
}

/// The result of `planner` on `ctx` as JSON without its timing.
fn outcome(ctx: &IndexedScene, planner: Planner) -> serde_json::Value {
    let mut v = serde_json::to_value(ctx.run(planner, None, 1).expect("the planner runs").result)
        .expect("a result serialises");
    v["metrics"]["time_ms"] = serde_json::Value::Null;
    v
}

#[test]
fn a_rejected_edit_leaves_the_scene_as_it_was() {
    let mut scene = Scene::new(moving()).expect("valid");
    let before = scene.scenario().clone();
    let err = scene
        .edit(|s| {
            s.obstacles[0].radius = -1.0;
            Ok(())
        })
        .expect_err("a negative radius is refused");
    assert!(
        err.to_string().contains("radius"),
        "the message names the radius: {err}"
    );
    assert!(
        scene.edit(|s| s.params.set("k_rep", f64::NAN)).is_err(),
        "NaN is refused"
    );
    assert!(
        scene
            .replace_obstacle(7, Obstacle::disc(DVec2::ONE, 1.0))
            .is_err(),
        "no obstacle 7"
    );
    assert!(scene.remove_obstacle(3).is_err(), "no obstacle 3");
    assert_eq!(
        scene.scenario(),
        &before,
        "every refused edit left the scene unchanged"
    );
}

#[test]
fn an_obstacles_motion_stays_with_it_through_add_replace_and_remove() {
    let mut scene = Scene::new(moving()).expect("valid");
    let i = scene
        .add_obstacle(Obstacle::disc(DVec2::new(3.0, 15.0), 0.7))
        .expect("added");
    assert_eq!(i, 3);
    assert_eq!(
        scene.scenario().trajectories.len(),
        4,
        "a still entry for the new disc"
    );
    assert!(scene.scenario().trajectories[3].is_none());
    scene
        .replace_obstacle(1, Obstacle::disc(DVec2::new(10.0, 12.0), 1.0))
        .expect("moved");
    let keys = &scene.scenario().trajectories[1]
        .as_ref()
        .expect("still keyframed")
        .keyframes;
    assert_eq!(
        keys[0].1,
        DVec2::new(10.0, 12.0),
        "the keyframes move with their disc"
    );
    assert_eq!(keys[1].1, DVec2::new(10.0, 16.0));
    assert_eq!(keys[2].1, DVec2::new(10.0, 12.0));
    scene.remove_obstacle(0).expect("removed");
    assert!(
        scene.scenario().trajectories[0].is_some(),
        "the keyframed disc is now obstacle 0 and keeps its trajectory"
    );
    scene.remove_obstacle(0).expect("removed");
    assert!(
        scene.scenario().trajectories.is_empty(),
        "no keyframed disc left: no trajectories at all"
    );
}

#[test]
fn after_any_run_of_edits_every_planner_gives_what_a_fresh_scene_gives() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut scene = Scene::new(moving()).expect("valid");
    for k in 0..24 {
        let n = scene.scenario().obstacles.len();
        let p = DVec2::new(rng.gen_range(3.0..17.0), rng.gen_range(3.0..17.0));
        let kept = match k % 6 {
            0 => scene
                .add_obstacle(Obstacle::disc(p, rng.gen_range(0.2..1.0)))
                .map(|_| ()),
            1 if n > 1 => scene.remove_obstacle(rng.gen_range(0..n)),
            2 => scene.replace_obstacle(rng.gen_range(0..n), Obstacle::disc(p, 0.6)),
            3 => scene.edit(|s| {
                s.start = DVec2::new(rng.gen_range(0.5..2.0), 1.0);
                Ok(())
            }),
            4 => scene.edit(|s| s.params.set("rho0", rng.gen_range(1.0..4.0))),
            _ => scene.edit(|s| s.params.set("robot_radius", rng.gen_range(0.0..0.3))),
        };
        // An edit that puts a disc on the start or goal is refused; the scene stays valid.
        let _ = kept;
        let fresh = IndexedScene::new(scene.scenario()).expect("the edited scene is valid");
        for info in PLANNERS {
            let planner = Planner::from_name(info.name).expect("a registry name");
            let (edited, afresh) = (outcome(scene.context(), planner), outcome(&fresh, planner));
            let brief = |v: &serde_json::Value| {
                format!("{} in {} steps", v["outcome"], v["metrics"]["steps"])
            };
            assert!(
                edited == afresh,
                "edit {k}: {} on the edited scene ({}) equals {0} on the same scene built afresh ({})",
                info.name,
                brief(&edited),
                brief(&afresh)
            );
        }
    }
}
