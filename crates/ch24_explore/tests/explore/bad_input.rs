//! Bad input is an error with a message, never a panic.

use ch24_explore::explore::Policy;
use ch24_explore::explore::{belief_from_pgm, World};
use ch24_explore::explore::{Config, Explorer};

#[test]
fn malformed_floorplans_are_errors_naming_the_problem() {
    let cases: [(&str, &str); 5] = [
        ("", "empty"),
        ("\n\n", "empty"),
        ("#####\n#R..#\n###", "line 3"),
        ("#####\n#R.?#\n#####", "line 2, column 4"),
        ("#####\n#...#\n#####", "no start"),
    ];
    for (text, needle) in cases {
        let e = World::from_ascii(text, 0.15).unwrap_err().to_string();
        assert!(e.contains(needle), "{text:?}: {e}");
    }
}

#[test]
fn start_inside_a_wall_is_an_error() {
    let mut w = World::apartment();
    let e = w.set_start(0, 0).unwrap_err().to_string();
    assert!(e.contains("inside a wall"), "{e}");
    let e = World::from_cells(3, 1, 0.15, vec![false, true, false], (1, 0)).unwrap_err();
    assert!(e.to_string().contains("inside a wall"), "{e}");
}

#[test]
fn malformed_pgm_is_an_error_naming_the_problem() {
    for (bad, message) in [
        (&b""[..], "the PGM file is empty"),
        (b"  \n", "missing PGM magic"),
        (
            b"P7 1 1 255 0",
            "not a PGM: magic \"P7\", expected \"P2\" or \"P5\"",
        ),
        (b"P2 2", "PGM header ends before the height"),
        (b"P2 2 2 255 0 0 0", "P2 data ends after 3 of 4 pixels"),
        (
            b"P2 1 1 9 10",
            "P2 pixel #0 \"10\" is not a number in 0..=9",
        ),
        (
            b"P5 2 2 255\n\x00",
            "P5 raster has 1 bytes, 4 needed for 2 × 2",
        ),
    ] {
        let e = belief_from_pgm(bad, 0.05).unwrap_err();
        assert_eq!(e.message, message, "{:?}", String::from_utf8_lossy(bad));
        assert_eq!((e.line, e.column), (None, None));
    }
    let e = belief_from_pgm(b"P2 1 1 255 0", f64::NAN).unwrap_err();
    assert_eq!(
        e.message,
        "resolution must be a positive number of metres (got NaN)"
    );
}

#[test]
fn negative_or_nan_w_c_and_epsilon_are_errors() {
    for (w_c, eps, needle) in [
        (-0.01, 1.0, "w_C"),
        (f64::NAN, 1.0, "w_C"),
        (2.01, 1.0, "w_C"),
        (0.35, -0.5, "ε"),
        (0.35, f64::NAN, "ε"),
        (0.35, f64::INFINITY, "ε"),
    ] {
        let cfg = Config::new(Policy::Utility).with_w_c(w_c).with_epsilon(eps);
        let e = Explorer::new(World::apartment(), cfg, 1).unwrap_err();
        assert!(e.contains(needle), "w_c {w_c} ε {eps}: {e}");
    }
    // The ends of the documented range are accepted.
    for w_c in [0.0, 2.0] {
        assert!(Explorer::new(
            World::apartment(),
            Config::new(Policy::Utility).with_w_c(w_c),
            1
        )
        .is_ok());
    }
}

#[test]
fn unknown_policy_name_is_an_error() {
    assert!(Policy::parse("frontier").unwrap_err().contains("frontier"));
    assert_eq!("nearest".parse::<Policy>(), Ok(Policy::Nearest));
}
