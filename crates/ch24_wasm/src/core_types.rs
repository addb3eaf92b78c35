//! The core's types as the bindings' generated declarations name them.
//!
//! `cargo test` writes the core's declarations from `ch24_explore`'s own tests
//! (`widgets/generated/Pose2.ts`, …); in this crate the core is an ordinary
//! dependency, so its types do not implement `ts_rs::TS` here. A binding type
//! with a core type in a field says so with `#[ts(as = "crate::core_types::Pose2")]`:
//! the marker below stands for the core's type, and the declaration written
//! for the binding type refers to the core's file (`import("./Pose2").Pose2`)
//! rather than declaring it a second time. A marker has no file of its own, so
//! exporting a binding type never rewrites one of the core's; it is an empty
//! enum, a name only.

macro_rules! declared_by_the_core {
    ($($name:ident),* $(,)?) => {$(
        #[doc = concat!("The core's `", stringify!($name), "`, declared in `", stringify!($name), ".ts`.")]
        pub(crate) enum $name {}

        impl ts_rs::TS for $name {
            type WithoutGenerics = Self;
            type OptionInnerType = Self;

            fn name(_: &ts_rs::Config) -> String {
                concat!("import(\"./", stringify!($name), "\").", stringify!($name)).to_owned()
            }

            fn inline(cfg: &ts_rs::Config) -> String {
                Self::name(cfg)
            }

            fn inline_flattened(cfg: &ts_rs::Config) -> String {
                Self::name(cfg)
            }
        }
    )*};
}

declared_by_the_core!(
    Branch,
    BranchSummary,
    Candidate,
    CovarianceEllipse,
    Criteria,
    EdgeView,
    LoopClosure,
    Pose2,
    Sigmas,
    StopReason,
);

/// A borrowed core candidate, flattened into the widget's candidate: the core's
/// `Candidate` and the view's own fields.
impl ts_rs::TS for crate::explorer::CoreCandidate<'_> {
    type WithoutGenerics = crate::explorer::CoreCandidate<'static>;
    type OptionInnerType = Self;

    fn name(cfg: &ts_rs::Config) -> String {
        <Candidate as ts_rs::TS>::name(cfg)
    }

    fn inline(cfg: &ts_rs::Config) -> String {
        <Candidate as ts_rs::TS>::inline(cfg)
    }

    fn inline_flattened(cfg: &ts_rs::Config) -> String {
        <Candidate as ts_rs::TS>::inline_flattened(cfg)
    }
}
