//! The Rust schema and `types/eyerac/v1.yml` are two views of one contract:
//! dora's own registry resolves every declared type to the exact Arrow type
//! the Rust side builds, and no type exists on one side only.

use arrow_schema::{DataType, Fields};
use dora_core::types::TypeRegistry;
use eyerac::schema::*;
use eyerac_system_tests::repo_root;

fn registry() -> TypeRegistry {
    let mut r = TypeRegistry::new();
    r.load_from_dir(&repo_root().join("types")).expect("types/ loads");
    r
}

fn declared(r: &TypeRegistry, urn: &str) -> Fields {
    let def = r.resolve(urn).unwrap_or_else(|| panic!("{urn} not declared in types/"));
    let schema = def.to_arrow_schema_with_registry(r).unwrap_or_else(|| panic!("{urn} does not resolve"));
    schema.fields().clone()
}

fn rust_fields<T: Nested>() -> Fields {
    match T::data_type() {
        DataType::Struct(f) => f,
        other => panic!("not a struct: {other}"),
    }
}

fn check<T: Nested>(r: &TypeRegistry, urn: &str) {
    let (decl, rust) = (declared(r, urn), rust_fields::<T>());
    let names = |f: &Fields| f.iter().map(|x| x.name().clone()).collect::<Vec<_>>();
    assert_eq!(names(&decl), names(&rust), "{urn}: field names and order");
    for (d, x) in decl.iter().zip(rust.iter()) {
        assert_eq!(d, x, "{urn}.{}", d.name());
    }
}

const RUST_TYPES: &[&str] = &[
    "FrameRef",
    "Image",
    "DepthImage",
    "Intrinsics",
    "CameraInfo",
    "Detections",
    "Fixation",
    "Gaze",
    "Selection",
    "MatchResult",
    "TaskGoal",
    "ArmState",
    "GoalStatus",
    "Cue",
    "GoalCancel",
    "Heartbeat",
];

#[test]
fn every_declared_type_matches_the_rust_schema() {
    let r = registry();
    check::<FrameRef>(&r, "eyerac/v1/FrameRef");
    check::<Intrinsics>(&r, "eyerac/v1/Intrinsics");
    check::<Image>(&r, Image::URN);
    check::<DepthImage>(&r, DepthImage::URN);
    check::<CameraInfo>(&r, CameraInfo::URN);
    check::<Detections>(&r, Detections::URN);
    check::<Fixation>(&r, Fixation::URN);
    check::<Gaze>(&r, Gaze::URN);
    check::<Selection>(&r, Selection::URN);
    check::<MatchResult>(&r, MatchResult::URN);
    check::<TaskGoal>(&r, TaskGoal::URN);
    check::<GoalStatus>(&r, GoalStatus::URN);
    check::<Cue>(&r, Cue::URN);
    check::<GoalCancel>(&r, GoalCancel::URN);
    check::<Heartbeat>(&r, Heartbeat::URN);
    check::<ArmState>(&r, ArmState::URN);
}

#[test]
fn no_type_is_declared_on_one_side_only() {
    let text = std::fs::read_to_string(repo_root().join("types/eyerac/v1.yml")).unwrap();
    let yaml: serde_yaml::Value = serde_yaml::from_str(&text).unwrap();
    let mut declared: Vec<String> = yaml["types"].as_mapping().unwrap().keys().map(|k| k.as_str().unwrap().to_string()).collect();
    declared.sort();
    let mut rust: Vec<String> = RUST_TYPES.iter().map(|s| s.to_string()).collect();
    rust.sort();
    assert_eq!(declared, rust);
}

#[test]
fn std_compatible_types_are_supersets_of_std() {
    // What `compatible with std/...` promises: a std consumer finds its fields.
    let r = registry();
    for (ours, std) in [(Image::URN, "std/media/v1/Image"), (DepthImage::URN, "std/media/v1/Image"), (Detections::URN, "std/vision/v1/Detection")] {
        let ours = declared(&r, ours);
        let theirs = declared(&r, std);
        let ours_schema = arrow_schema::Schema::new(ours);
        let theirs_schema = arrow_schema::Schema::new(theirs);
        dora_core::types::schema_compatible(&theirs_schema, &ours_schema).unwrap_or_else(|e| panic!("{std}: {e}"));
    }
    let pc = declared(&r, "std/media/v1/PointCloud");
    assert_eq!(pc, rust_fields::<PointCloud>());
    assert_eq!(declared(&r, "std/math/v1/Pose"), rust_fields::<Pose>());
    assert_eq!(declared(&r, "std/math/v1/Transform"), rust_fields::<Transform>());
    assert_eq!(declared(&r, "std/vision/v1/BoundingBox"), rust_fields::<BoundingBox>());
}
