//! Ours: Gazebo/SDF worlds as scenarios (`apf import`), and the shipped BARN worlds.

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
fn a_box_is_imported_as_the_same_box() {
    let b = "<model name='wall'><static>1</static><pose frame=>4 2 0 0 0 0.3</pose><link name='l'><collision name='c'><geometry><box><size>3 0.5 1</size></box></geometry></collision></link></model>";
    let w = import_sdf(&world(b), &opts()).unwrap();
    assert_eq!(w.boxes, 1);
    let obs = &w.scenario.obstacles;
    assert_eq!(obs.len(), 1, "one box, not a row of discs");
    let o = &obs[0];
    assert!(!o.is_disc(), "a box shape");
    // Exact: its corners are on the surface, points 1 cm outside its sides are outside.
    let (c, yaw) = (DVec2::new(4.0, 2.0), 0.3f64);
    let (u, v) = (
        DVec2::from_angle(yaw),
        DVec2::from_angle(yaw + std::f64::consts::FRAC_PI_2),
    );
    for (a, b) in [(1.5, 0.25), (-1.5, 0.25), (1.5, -0.25), (-1.5, -0.25)] {
        let p = c + u * a + v * b;
        assert!(
            distance_point_circle(p, o).abs() < 1e-9,
            "corner {p} on the surface"
        );
    }
    for p in [c + v * 0.26, c - v * 0.26, c + u * 1.51] {
        assert!(
            (distance_point_circle(p, o) - 0.01).abs() < 1e-9,
            "{p} is 1 cm outside the box"
        );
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

// ---- Ours: an importer that keeps what is in the file ----------------------

fn covered(discs: &[apf::geometry::Obstacle], p: DVec2) -> bool {
    discs.iter().any(|d| distance_point_circle(p, d) <= 1e-9)
}

#[test]
fn a_lying_cylinder_keeps_its_footprint_a_slab_and_a_lintel_are_dropped() {
    // gazebo-classic's shapes.world: a cylinder of r 0.5, length 1 turned on its side (pitch
    // 90 degrees): its footprint is a 1 x 1 m square, not a 0.5 m disc.
    let lying = "<model name='log'><static>1</static><pose>0 -1.5 0.5 0 1.5707963267948966 0</pose><link name='l'><collision name='c'><geometry><cylinder><radius>0.5</radius><length>1.0</length></cylinder></geometry></collision></link></model>";
    let slab = "<model name='slab'><static>1</static><pose>0 0 -0.05 0 0 0</pose><link name='l'><collision name='c'><geometry><box><size>20 20 0.1</size></box></geometry></collision></link></model>";
    let lintel = "<model name='door'><static>1</static><pose>5 5 2.2 0 0 0</pose><link name='l'><collision name='c'><geometry><box><size>1.2 0.2 0.3</size></box></geometry></collision></link></model>";
    let w = import_sdf(&world(&format!("{lying}{slab}{lintel}")), &opts()).unwrap();
    assert_eq!(w.summary.below, 1, "the ground slab is below the slice");
    assert_eq!(w.summary.above, 1, "the lintel is above it");
    assert_eq!(w.summary.rows, 1, "the lying cylinder is a box");
    let d = &w.scenario.obstacles;
    for i in 0..=20 {
        for j in 0..=20 {
            let p = DVec2::new(-0.5 + i as f64 / 20.0, -2.0 + j as f64 / 20.0);
            assert!(
                covered(d, p),
                "the lying cylinder's footprint point {p} is covered"
            );
        }
    }
    // Exact: 5 cm beyond the square is free.
    assert!(
        !covered(d, DVec2::new(0.55, -1.5)),
        "the footprint is not enlarged"
    );
    // A standing cylinder stays one exact disc.
    let w = import_sdf(&world(&cylinder("a", 3.0, 1.0, 0.5)), &opts()).unwrap();
    assert_eq!(w.summary.discs, 1);
    assert_eq!(w.scenario.obstacles[0].radius, 0.5);
}

#[test]
fn a_file_whose_models_yield_nothing_is_an_error_that_says_why() {
    // The official TurtleBot3 world's shape: the arena is an include inside a model.
    let text = world(
        "<model name='arena'><include><uri>model://turtlebot3_square</uri></include></model>",
    );
    let e = import_sdf(&text, &opts()).unwrap_err().to_string();
    assert!(e.contains("no obstacle imported"), "{e}");
    assert!(
        e.contains("model://turtlebot3_square"),
        "names the include: {e}"
    );
    // Only the ground and the sun: an empty world, not an error.
    let w = import_sdf(&world(""), &opts()).unwrap();
    assert!(w.scenario.obstacles.is_empty());
}

#[test]
fn warnings_are_one_per_model_and_reason_with_their_full_name() {
    let meshes: String = (0..79)
        .map(|k| format!("<collision name='c{k}'><geometry><mesh><uri>part{k}.dae</uri></mesh></geometry></collision>"))
        .collect();
    let text = world(&format!(
        "{}<model name='shelf'><static>1</static><model name='parts'><static>1</static><link name='l'>{meshes}</link></model></model>",
        cylinder("a", 3.0, 1.0, 0.5)
    ));
    let w = import_sdf(&text, &opts()).unwrap();
    assert_eq!(w.warnings.len(), 1, "one warning, not 79: {:?}", w.warnings);
    assert!(
        w.warnings[0].starts_with("model shelf::parts: a <mesh> skipped")
            && w.warnings[0].ends_with("(79 shapes)"),
        "{}",
        w.warnings[0]
    );
    assert_eq!(w.summary.skipped, 79);
    // --skip leaves a model out by its name or its full name.
    let w = import_sdf(
        &world(&format!(
            "{}{}",
            cylinder("a", 3.0, 1.0, 0.5),
            cylinder("b", 6.0, 1.0, 0.5)
        )),
        &ImportOptions {
            skip: vec!["b".into()],
            ..opts()
        },
    )
    .unwrap();
    assert_eq!(w.scenario.obstacles.len(), 1);
}

#[cfg(not(target_family = "wasm"))]
#[test]
fn includes_resolve_from_the_model_folders_wherever_they_are_and_meshes_are_read() {
    let dir = std::env::temp_dir().join(format!("apf-models-{}", std::process::id()));
    let m = dir.join("crate_box");
    std::fs::create_dir_all(m.join("meshes")).unwrap();
    // A model with a box and an STL mesh (a 2 x 1 x 1 m block) beside it.
    std::fs::write(
        m.join("model.sdf"),
        "<sdf version='1.6'><model name='crate_box'><static>1</static><pose>0 0 0 0 0 0</pose><link name='l'><collision name='c'><pose>0 0 0.5 0 0 0</pose><geometry><box><size>1 1 1</size></box></geometry></collision><collision name='m'><pose>3 0 0 0 0 0</pose><geometry><mesh><uri>model://crate_box/meshes/block.stl</uri></mesh></geometry></collision></link></model></sdf>",
    )
    .unwrap();
    let mut stl = String::from("solid block\n");
    for (a, b, c) in [
        ([0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [2.0, 1.0, 1.0]),
        ([0.0, 0.0, 0.0], [0.0, 1.0, 1.0], [2.0, 1.0, 1.0]),
    ] {
        stl += &format!("facet normal 0 0 1\nouter loop\nvertex {} {} {}\nvertex {} {} {}\nvertex {} {} {}\nendloop\nendfacet\n", a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2]);
    }
    stl += "endsolid block\n";
    std::fs::write(m.join("meshes/block.stl"), stl).unwrap();
    // The include inside a model, turned by the outer model and placed by its own pose.
    let text = world("<model name='store'><static>1</static><pose>10 0 0 0 0 1.5707963267948966</pose><include><uri>model://crate_box</uri><name>crate1</name><pose>2 0 0 0 0 0</pose></include></model>");
    let w = import_sdf(
        &text,
        &ImportOptions {
            models: vec![dir.clone()],
            ..opts()
        },
    )
    .unwrap();
    assert_eq!(w.summary.includes, 1);
    assert_eq!(w.summary.rows, 2, "the box and the mesh");
    // The crate's centre: the store's (10, 0) plus its 90-degree turn of (2, 0) = (10, 2).
    assert!(
        covered(&w.scenario.obstacles, DVec2::new(10.0, 2.0)),
        "the box at (10, 2): {:?}",
        w.scenario.obstacles
    );
    // The mesh block at the crate's (3..5, 0..1), turned: x 9..10, y 5..7.
    for p in [
        DVec2::new(9.05, 5.05),
        DVec2::new(9.95, 6.95),
        DVec2::new(9.5, 6.0),
    ] {
        assert!(
            covered(&w.scenario.obstacles, p),
            "the mesh's footprint point {p}"
        );
    }
    assert!(w.warnings.is_empty(), "{:?}", w.warnings);
    std::fs::remove_dir_all(&dir).ok();
}

/// The TurtleBot3 stage-2 world of `../shared/benchmarks/gazebo` (public data, not part of the
/// project): its arena is an include, found with `--models`.
#[cfg(not(target_family = "wasm"))]
#[test]
fn turtlebot3_stage_2_gets_its_arena_walls_from_the_model_folder() {
    let root = std::env::var_os("APF_BENCHMARKS").map_or_else(
        || std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/benchmarks"),
        std::path::PathBuf::from,
    );
    let g = root.join("gazebo");
    let Ok(text) = std::fs::read_to_string(g.join("tb3_stage_2.world")) else {
        eprintln!(
            "SKIPPED: no Gazebo samples at {} (set APF_BENCHMARKS)",
            g.display()
        );
        return;
    };
    let o = ImportOptions {
        start: Some(DVec2::new(-1.5, -1.5)),
        goal: Some(DVec2::new(1.5, 1.5)),
        ..ImportOptions::default()
    };
    let bare = import_sdf(&text, &o).unwrap();
    assert!(
        bare.warnings
            .iter()
            .any(|w| w.contains("model://turtlebot3_square")),
        "{:?}",
        bare.warnings
    );
    let full = import_sdf(
        &text,
        &ImportOptions {
            models: vec![g.join("models")],
            ..o
        },
    )
    .unwrap();
    assert_eq!(full.summary.includes, 1);
    assert_eq!(full.summary.rows, 4, "the arena's four walls");
    // A wall point: the arena is 4 x 4 m, its wall at y = 1.925.
    assert!(covered(&full.scenario.obstacles, DVec2::new(0.0, 1.925)));
    assert!(full.scenario.obstacles.len() > bare.scenario.obstacles.len());
}

#[test]
fn an_include_whose_model_is_in_no_folder_is_skipped_with_a_warning_that_says_where_it_looked() {
    // A box beside it, so that something is imported (a world with nothing is an error).
    let text = world("<model name='crate'><static>1</static><pose>2 2 0 0 0 0</pose><link name='l'><collision name='c'><pose>0 0 0.5 0 0 0</pose><geometry><box><size>1 1 1</size></box></geometry></collision></link></model><include><uri>model://nowhere_box</uri><name>lost</name></include>");
    let bare = import_sdf(&text, &opts()).unwrap();
    assert_eq!(bare.summary.includes, 0, "nothing was included");
    assert_eq!(bare.summary.skipped, 1, "the include is counted as skipped");
    assert!(
        bare.warnings
            .iter()
            .any(|w| w.contains("<include> of `model://nowhere_box`")
                && w.contains("no --models folder given (like GAZEBO_MODEL_PATH)")),
        "without --models the warning says none was given: {:?}",
        bare.warnings
    );
    let folder = std::path::PathBuf::from("no-such-models-folder");
    let looked = import_sdf(
        &text,
        &ImportOptions {
            models: vec![folder.clone()],
            ..opts()
        },
    )
    .unwrap();
    assert!(
        looked
            .warnings
            .iter()
            .any(|w| w.contains(&format!("not found in {}", folder.display()))),
        "with --models the warning names the folders searched: {:?}",
        looked.warnings
    );
}
