//! Chain descriptions in TOML or JSON (`examples/chains/` has examples).
//!
//! Every key is optional except that the chain's length must follow from `balls`, `masses`
//! or `velocities`; unknown keys are refused. In TOML:
//!
//! ```toml
//! balls = 200            # or the length of `masses`
//! mass = 1.0             # every ball, unless `masses` lists them one by one
//! masses = [2.0, 1.0]    # ball 1 first
//! stiffness = 1.0        # every contact k [x]_+^n, unless `contacts` lists them
//! exponent = 1.5
//! contacts = [{ stiffness = 1.0, exponent = 1.5 }]   # N - 1 of them
//! left = "free"          # or "wall"
//! right = "wall"
//! wall = { stiffness = 2.83, exponent = 1.5 }        # the walls' law (default: the contacts')
//! precompression = 0.0   # a static force; needs walls at both ends
//! tolerance = 1e-14
//! end_time = 300.0       # needed between two walls
//! strikers = [{ ball = 1, velocity = 1.0 }]           # default: ball 1 at unit speed
//! velocities = [1.0, 0.0]                             # instead of strikers: every ball
//! wave = { crest = 20, peak = 1.0 }                   # instead: the exact wave
//! ```
//!
//! JSON takes the same keys (`{"balls": 200, "strikers": [{"ball": 1, "velocity": 1}]}`).

use serde::Deserialize;

use super::error::ChainError;
use super::setup::{ContactLaw, End, Setup, Start, Striker};
use super::{HARD_MAX_BALLS, MAX_BALLS, tolerance_for};
use crate::error::Result;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Law {
    stiffness: f64,
    exponent: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct StrikerEntry {
    ball: usize,
    velocity: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct WaveEntry {
    crest: usize,
    #[serde(default = "one")]
    peak: f64,
}

fn one() -> f64 {
    1.0
}

#[derive(Deserialize, Clone, Copy, PartialEq)]
#[serde(rename_all = "lowercase")]
enum EndKind {
    Free,
    Wall,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Description {
    balls: Option<usize>,
    mass: Option<f64>,
    masses: Option<Vec<f64>>,
    stiffness: Option<f64>,
    exponent: Option<f64>,
    contacts: Option<Vec<Law>>,
    left: Option<EndKind>,
    right: Option<EndKind>,
    wall: Option<Law>,
    precompression: Option<f64>,
    tolerance: Option<f64>,
    end_time: Option<f64>,
    strikers: Option<Vec<StrikerEntry>>,
    velocities: Option<Vec<f64>>,
    wave: Option<WaveEntry>,
}

/// Reads a chain description; `path` names it in messages and its extension (`.json`, or
/// anything else for TOML) says how to read it. The length is checked against
/// [`MAX_BALLS`] (unless `force`) before anything of that size is built.
pub fn parse(text: &str, path: &str, force: bool) -> Result<Setup> {
    let fail = |message: String| ChainError::File {
        path: path.to_string(),
        message,
    };
    let d: Description = if path.ends_with(".json") {
        serde_json::from_str(text).map_err(|e| fail(e.to_string()))?
    } else {
        toml::from_str(text).map_err(|e| {
            let line = e.span().map(|s| {
                text.as_bytes()[..s.start.min(text.len())]
                    .iter()
                    .filter(|&&b| b == b'\n')
                    .count()
                    + 1
            });
            let message = e.message().replace('\n', " ");
            fail(match line {
                Some(l) => format!("line {l}: {message}"),
                None => message,
            })
        })?
    };
    let lengths = [
        ("balls", d.balls),
        ("masses", d.masses.as_ref().map(Vec::len)),
        ("velocities", d.velocities.as_ref().map(Vec::len)),
        (
            "contacts (plus one)",
            d.contacts.as_ref().map(|c| c.len() + 1),
        ),
    ];
    let mut balls = None;
    for (what, len) in lengths {
        if let Some(len) = len {
            match balls {
                None => balls = Some((what, len)),
                Some((first, n)) if n != len => {
                    return Err(
                        fail(format!("{what} gives {len} balls but {first} gives {n}")).into(),
                    );
                }
                _ => {}
            }
        }
    }
    let balls = balls.map_or(100, |(_, n)| n);
    if balls > HARD_MAX_BALLS {
        return Err(ChainError::FarTooManyBalls {
            balls,
            limit: HARD_MAX_BALLS,
        }
        .into());
    }
    if balls > MAX_BALLS && !force {
        return Err(ChainError::TooManyBalls {
            balls,
            limit: MAX_BALLS,
        }
        .into());
    }
    if d.mass.is_some() && d.masses.is_some() {
        return Err(fail("give either mass or masses, not both".into()).into());
    }
    let starts = [
        d.strikers.is_some(),
        d.velocities.is_some(),
        d.wave.is_some(),
    ];
    if starts.iter().filter(|&&s| s).count() > 1 {
        return Err(fail("give one of strikers, velocities and wave".into()).into());
    }
    let law = ContactLaw {
        stiffness: d.stiffness.unwrap_or(1.0),
        exponent: d.exponent.unwrap_or(1.5),
    };
    if d.contacts.is_some() && (d.stiffness.is_some() || d.exponent.is_some()) {
        return Err(
            fail("give either stiffness and exponent, or contacts, not both".into()).into(),
        );
    }
    let contacts: Vec<ContactLaw> = match d.contacts {
        Some(c) => c
            .into_iter()
            .map(|l| ContactLaw {
                stiffness: l.stiffness,
                exponent: l.exponent,
            })
            .collect(),
        None => vec![law; balls.saturating_sub(1)],
    };
    let wall_law = d
        .wall
        .map_or(contacts.first().copied().unwrap_or(law), |l| ContactLaw {
            stiffness: l.stiffness,
            exponent: l.exponent,
        });
    let end = |kind: Option<EndKind>| match kind {
        Some(EndKind::Wall) => End::Wall(wall_law),
        _ => End::Free,
    };
    let start = if let Some(v) = d.velocities {
        Start::Velocities(v)
    } else if let Some(w) = d.wave {
        Start::Wave {
            crest: w.crest,
            peak: w.peak,
        }
    } else {
        Start::Strikers(
            d.strikers
                .unwrap_or_else(|| {
                    vec![StrikerEntry {
                        ball: 1,
                        velocity: 1.0,
                    }]
                })
                .into_iter()
                .map(|s| Striker {
                    ball: s.ball,
                    velocity: s.velocity,
                })
                .collect(),
        )
    };
    let setup = Setup {
        masses: d
            .masses
            .unwrap_or_else(|| vec![d.mass.unwrap_or(1.0); balls]),
        contacts,
        left: end(d.left),
        right: end(d.right),
        start,
        precompression: d.precompression.unwrap_or(0.0),
        tolerance: d.tolerance.unwrap_or_else(|| tolerance_for(balls)),
        end_time: d.end_time,
    };
    setup.validate(force)?;
    Ok(setup)
}
