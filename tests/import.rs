//! Ours (issue 16): Gazebo/SDF worlds as scenarios (`apf import`), and the shipped BARN worlds.

#[cfg(target_family = "wasm")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use apf::geometry::distance_point_circle;
use apf::import::{import_sdf, Convention, ImportOptions};
use glam::DVec2;

fn world(models: &str) -> String {
    format!("<?xml version=\"1.0\" ?>\n<sdf version='1.6'><world name='test'>\n<include><uri>model://ground_plane</uri></include>\n{models}\n</world></sdf>")
}

fn cylinder(name: &str, x: f64, y: f64, r: f64) -> String {
    format!(
        "<model name='{name}'><static>1</static><pose frame=''>{x} {y} 0 0 0 0</pose><link name='link'><collision name='c'><geometry><cylinder><radius>{r}</radius><length>1</length></cylinder></geometry></collision><visual name='v'><geometry><cylinder><radius>9</radius></cylinder></geometry></visual></link></model>"
    )
}

fn opts() -> ImportOptions {
    ImportOptions {
        start: Some(DVec2::new(0.0, 0.0)),
        goal: Some(DVec2::new(10.0, 0.0)),
        ..ImportOptions::default()
    }
}

#[test]
fn cylinders_become_discs_of_their_collision_radius_at_their_pose() {
    let text = world(&format!(
        "{}{}",
        cylinder("a", 3.0, 1.0, 0.5),
        cylinder("b", 6.0, -1.0, 0.25)
    ));
    let w = import_sdf(&text, &opts()).unwrap();
    assert_eq!(w.discs, 2, "two cylinders");
    let o = &w.scenario.obstacles;
    assert_eq!(o.len(), 2);
    assert_eq!(
        (o[0].center, o[0].radius),
        (DVec2::new(3.0, 1.0), 0.5),
        "the collision radius, not the visual one"
    );
    assert_eq!((o[1].center, o[1].radius), (DVec2::new(6.0, -1.0), 0.25));
    assert!(
        w.warnings.is_empty(),
        "ground plane and static cylinders need no warning: {:?}",
        w.warnings
    );
    // Bounds default to the discs, start and goal plus 1 m.
    assert_eq!(w.scenario.bounds, [-1.0, -2.25, 11.0, 2.5]);
}

#[test]
fn poses_compose_and_a_state_block_takes_precedence() {
    // Model at (2, 0) turned 90 degrees, link offset (1, 0) in the model's frame: (2, 1).
    let nested = "<model name='m'><static>true</static><pose>2 0 0 0 0 1.5707963267948966</pose><link name='l'><pose>1 0 0 0 0 0</pose><collision name='c'><geometry><sphere><radius>0.3</radius></sphere></geometry></collision></link></model>";
    let w = import_sdf(&world(nested), &opts()).unwrap();
    let c = w.scenario.obstacles[0].center;
    assert!(
        (c - DVec2::new(2.0, 1.0)).length() < 1e-12,
        "composed pose: {c}"
    );
    let with_state = world(&format!(
        "{}<state world_name='test'><model name='a'><pose frame=''>5 0.5 0 0 0 0</pose></model></state>",
        cylinder("a", 3.0, 1.0, 0.5)
    ));
    let w = import_sdf(&with_state, &opts()).unwrap();
    assert_eq!(
        w.scenario.obstacles[0].center,
        DVec2::new(5.0, 0.5),
        "the <state> pose wins, as in Gazebo"
    );
}

#[test]
fn a_box_becomes_discs_that_cover_it() {
    let b = "<model name='wall'><static>1</static><pose frame=>4 2 0 0 0 0.3</pose><link name='l'><collision name='c'><geometry><box><size>3 0.5 1</size></box></geometry></collision></link></model>";
    let w = import_sdf(&world(b), &opts()).unwrap();
    assert_eq!(w.boxes, 1);
    let discs = &w.scenario.obstacles;
    assert_eq!(discs.len(), 6, "ceil(3 / 0.5) cells along the long side");
    // Every point of the box (sampled) lies in some disc: a conservative superset.
    let (c, yaw) = (DVec2::new(4.0, 2.0), 0.3f64);
    let (u, v) = (
        DVec2::from_angle(yaw),
        DVec2::from_angle(yaw + std::f64::consts::FRAC_PI_2),
    );
    for i in 0..=60 {
        for j in 0..=10 {
            let p = c + u * (-1.5 + 3.0 * i as f64 / 60.0) + v * (-0.25 + 0.5 * j as f64 / 10.0);
            assert!(
                discs.iter().any(|d| distance_point_circle(p, d) <= 1e-9),
                "box point {p} is in no disc"
            );
        }
    }
}

#[test]
fn what_cannot_be_expressed_is_said() {
    let text = world(&format!(
        "<include><uri>model://table</uri></include>{}<model name='mover'><pose>1 5 0 0 0 0</pose><link name='l'><collision name='c'><geometry><cylinder><radius>0.5</radius></cylinder></geometry></collision></link><plugin name='p' filename='p.so'/></model><model name='mesh'><static>1</static><link name='l'><collision name='c'><geometry><mesh><uri>x.dae</uri></mesh></geometry></collision></link></model>",
        cylinder("a", 3.0, 1.0, 0.5)
    ));
    let w = import_sdf(&text, &opts()).unwrap();
    let all = w.warnings.join("\n");
    assert!(all.contains("model://table"), "an include is named: {all}");
    assert!(
        all.contains("mover") && all.contains("plugin"),
        "a moving model is named: {all}"
    );
    assert!(all.contains("<mesh>"), "a mesh is named: {all}");
    assert_eq!(
        w.scenario.obstacles.len(),
        2,
        "the cylinder and the mover where it stands"
    );
}

#[test]
fn bad_files_get_specific_errors() {
    let cases = [
        ("not xml <", "not well-formed XML"),
        ("<gazebo/>", "no <world>"),
        (world("<model name='a'><pose>1 x 0 0 0 0</pose></model>").leak(), "is not a number"),
        (world("<model name='a'><link name='l'><collision name='c'><geometry><box><size>-1 2 1</size></box></geometry></collision></link></model>").leak(), "two positive sides"),
    ];
    for (text, want) in cases {
        let e = import_sdf(text, &opts()).unwrap_err().to_string();
        assert!(e.contains(want), "expected `{want}` in: {e}");
    }
    let e = import_sdf(&world(""), &ImportOptions::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("--start"), "no start and goal: {e}");
    // A start inside a cylinder is the scenario's own error.
    let mut o = opts();
    o.start = Some(DVec2::new(3.0, 1.0));
    let e = import_sdf(&world(&cylinder("a", 3.0, 1.0, 0.5)), &o)
        .unwrap_err()
        .to_string();
    assert!(e.contains("inside obstacle"), "{e}");
}

#[test]
fn the_barn_convention_sets_the_task() {
    let w = import_sdf(
        &world(&cylinder("c", -1.0, 6.0, 0.075)),
        &ImportOptions {
            convention: Convention::Barn,
            ..ImportOptions::default()
        },
    )
    .unwrap();
    let s = &w.scenario;
    assert_eq!(
        (s.start, s.goal),
        (DVec2::new(-2.25, 3.0), DVec2::new(-2.25, 13.0))
    );
    assert_eq!(s.bounds, [-4.5, 0.0, 0.0, 14.0]);
    assert_eq!(s.params.goal_tolerance, 1.0, "the challenge's 1 m");
    assert_eq!(s.params.robot_radius, 0.27, "the Jackal's disc");
    assert!(s.params.step_max <= 0.1);
}
