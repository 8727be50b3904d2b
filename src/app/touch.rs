//! Touch gestures, as on a tablet or an interactive whiteboard, turned into what a mouse does:
//! one finger drags what the left button drags, a tap clicks, two fingers pinch (zoom about
//! their centre, and pan as the centre moves). Free of winit: the window feeds it each touch's
//! id, phase and position (target pixels) and applies the [`Gesture`]s that come back
//! ([`crate::app::input::Pointer`]).
//!
//! A finger that lands does nothing until it either moves more than the slop (then the drag
//! begins where it landed, so the joint point under it is picked up) or lifts (a tap, a click
//! where it landed). So a second finger arriving before the first has moved makes a pinch
//! without first setting the joints or the pose under the first. Once two fingers have pinched,
//! the fingers left on the screen do nothing until all have lifted. A third finger is ignored.

/// How far, in points, a finger may wander and still tap.
pub const TAP_SLOP_POINTS: f32 = 8.0;

/// Two fingers closer than this (pixels) give no scale: their distance is too noisy.
const MIN_PINCH_DISTANCE: f32 = 4.0;

/// The largest change of scale one event may make (a finger jumping across the screen).
const MAX_STEP_SCALE: f32 = 4.0;

/// What a touch did, as winit's `TouchPhase`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// The finger landed.
    Started,
    /// The finger moved.
    Moved,
    /// The finger lifted.
    Ended,
    /// The system took the touch away (a gesture of its own, the page losing focus).
    Cancelled,
}

/// What the window does in answer to touches, in the terms of the mouse.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Gesture {
    /// The left button is pressed at this position.
    Press([f32; 2]),
    /// The pointer moved here with the button held.
    Move([f32; 2]),
    /// The button is released.
    Release,
    /// Two fingers: the view under `start` (where the pinch began) zooms by `scale` (greater
    /// than 1 when the fingers spread) about the fingers' centre, and pans so that what was
    /// under the centre at `from` is now under `to`.
    Pinch {
        /// The fingers' centre when the pinch began: it decides which view the pinch is in.
        start: [f32; 2],
        /// The centre before this step.
        from: [f32; 2],
        /// The centre after this step.
        to: [f32; 2],
        /// The ratio of the fingers' distance after this step to that before.
        scale: f32,
    },
}

/// A finger on the screen.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Finger {
    id: u64,
    pos: [f32; 2],
}

/// What the fingers on the screen are doing.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Mode {
    /// No finger.
    Idle,
    /// One finger, still within the slop of where it landed.
    Pending { finger: Finger, landed: [f32; 2] },
    /// One finger dragging.
    Dragging { finger: Finger },
    /// Two fingers.
    Pinching {
        a: Finger,
        b: Finger,
        start: [f32; 2],
    },
    /// Fingers left after a pinch (or a drag interrupted by a second finger): nothing until
    /// all have lifted. Holds the ids still down.
    Spent { down: [Option<u64>; 2] },
}

/// The gesture recogniser: the fingers it follows and what they are doing.
#[derive(Debug, Clone)]
pub struct Touches {
    mode: Mode,
}

impl Default for Touches {
    fn default() -> Self {
        Touches { mode: Mode::Idle }
    }
}

fn distance(a: [f32; 2], b: [f32; 2]) -> f32 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

fn centre(a: [f32; 2], b: [f32; 2]) -> [f32; 2] {
    [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0]
}

impl Touches {
    /// Whether any finger it follows is down (the window then ignores mouse buttons, which
    /// some systems emulate from the same touch).
    pub fn is_active(&self) -> bool {
        self.mode != Mode::Idle
    }

    /// Whether the finger `id` is one it follows.
    pub fn follows(&self, id: u64) -> bool {
        match self.mode {
            Mode::Idle => false,
            Mode::Pending { finger, .. } | Mode::Dragging { finger } => finger.id == id,
            Mode::Pinching { a, b, .. } => a.id == id || b.id == id,
            Mode::Spent { down } => down.contains(&Some(id)),
        }
    }

    /// Touch `id` at `pos` (target pixels) in `phase`; `slop` is how far (pixels) a finger may
    /// move and still tap. Returns what the window should do, in order. Positions that are
    /// not finite are ignored.
    pub fn event(&mut self, id: u64, phase: Phase, pos: [f32; 2], slop: f32) -> Vec<Gesture> {
        if !(pos[0].is_finite() && pos[1].is_finite()) {
            return Vec::new();
        }
        let finger = Finger { id, pos };
        let (mode, out) = match phase {
            Phase::Started => self.started(finger),
            Phase::Moved => self.moved(finger, slop),
            Phase::Ended => self.lifted(finger, true),
            Phase::Cancelled => self.lifted(finger, false),
        };
        self.mode = mode;
        out
    }

    fn started(&self, finger: Finger) -> (Mode, Vec<Gesture>) {
        match self.mode {
            Mode::Idle => (
                Mode::Pending {
                    finger,
                    landed: finger.pos,
                },
                vec![],
            ),
            // A second finger: a pinch, from where both are now.
            Mode::Pending { finger: a, .. } => (pinch(a, finger), vec![]),
            // During a drag: the drag ends where it is, and the two fingers pinch.
            Mode::Dragging { finger: a } => (pinch(a, finger), vec![Gesture::Release]),
            // A third finger, or one landing after a pinch: ignored.
            Mode::Pinching { .. } | Mode::Spent { .. } => (self.mode, vec![]),
        }
    }

    fn moved(&self, finger: Finger, slop: f32) -> (Mode, Vec<Gesture>) {
        match self.mode {
            Mode::Pending { finger: f, landed } if f.id == finger.id => {
                if distance(landed, finger.pos) > slop {
                    (
                        Mode::Dragging { finger },
                        vec![Gesture::Press(landed), Gesture::Move(finger.pos)],
                    )
                } else {
                    (Mode::Pending { finger, landed }, vec![])
                }
            }
            Mode::Dragging { finger: f } if f.id == finger.id => {
                (Mode::Dragging { finger }, vec![Gesture::Move(finger.pos)])
            }
            Mode::Pinching { a, b, start } if a.id == finger.id || b.id == finger.id => {
                let (na, nb) = if a.id == finger.id {
                    (finger, b)
                } else {
                    (a, finger)
                };
                let (before, after) = (distance(a.pos, b.pos), distance(na.pos, nb.pos));
                let scale = if before >= MIN_PINCH_DISTANCE && after >= MIN_PINCH_DISTANCE {
                    (after / before).clamp(1.0 / MAX_STEP_SCALE, MAX_STEP_SCALE)
                } else {
                    1.0
                };
                let gesture = Gesture::Pinch {
                    start,
                    from: centre(a.pos, b.pos),
                    to: centre(na.pos, nb.pos),
                    scale,
                };
                (
                    Mode::Pinching {
                        a: na,
                        b: nb,
                        start,
                    },
                    vec![gesture],
                )
            }
            _ => (self.mode, vec![]),
        }
    }

    /// Finger `finger` lifted (`ended`) or was taken away.
    fn lifted(&self, finger: Finger, ended: bool) -> (Mode, Vec<Gesture>) {
        match self.mode {
            Mode::Pending { finger: f, landed } if f.id == finger.id => {
                // A tap clicks where the finger landed; a cancelled touch does nothing.
                let out = if ended {
                    vec![Gesture::Press(landed), Gesture::Release]
                } else {
                    vec![]
                };
                (Mode::Idle, out)
            }
            Mode::Dragging { finger: f } if f.id == finger.id => {
                let mut out = Vec::with_capacity(2);
                if ended {
                    out.push(Gesture::Move(finger.pos));
                }
                out.push(Gesture::Release);
                (Mode::Idle, out)
            }
            Mode::Pinching { a, b, .. } if a.id == finger.id || b.id == finger.id => {
                let other = if a.id == finger.id { b.id } else { a.id };
                (
                    Mode::Spent {
                        down: [Some(other), None],
                    },
                    vec![],
                )
            }
            Mode::Spent { mut down } if down.contains(&Some(finger.id)) => {
                for d in &mut down {
                    if *d == Some(finger.id) {
                        *d = None;
                    }
                }
                let mode = if down == [None, None] {
                    Mode::Idle
                } else {
                    Mode::Spent { down }
                };
                (mode, vec![])
            }
            _ => (self.mode, vec![]),
        }
    }
}

fn pinch(a: Finger, b: Finger) -> Mode {
    Mode::Pinching {
        a,
        b,
        start: centre(a.pos, b.pos),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SLOP: f32 = 8.0;

    fn run(t: &mut Touches, events: &[(u64, Phase, [f32; 2])]) -> Vec<Gesture> {
        events
            .iter()
            .flat_map(|&(id, phase, pos)| t.event(id, phase, pos, SLOP))
            .collect()
    }

    #[test]
    fn a_tap_clicks_where_the_finger_landed() {
        let mut t = Touches::default();
        let out = run(
            &mut t,
            &[
                (1, Phase::Started, [100.0, 50.0]),
                (1, Phase::Moved, [103.0, 52.0]),
                (1, Phase::Ended, [104.0, 53.0]),
            ],
        );
        assert_eq!(out, vec![Gesture::Press([100.0, 50.0]), Gesture::Release]);
        assert!(!t.is_active());
    }

    #[test]
    fn a_drag_starts_where_the_finger_landed_once_it_leaves_the_slop() {
        let mut t = Touches::default();
        let out = run(
            &mut t,
            &[
                (7, Phase::Started, [10.0, 10.0]),
                (7, Phase::Moved, [15.0, 10.0]),
                (7, Phase::Moved, [30.0, 10.0]),
                (7, Phase::Moved, [40.0, 20.0]),
                (7, Phase::Ended, [45.0, 20.0]),
            ],
        );
        assert_eq!(
            out,
            vec![
                Gesture::Press([10.0, 10.0]),
                Gesture::Move([30.0, 10.0]),
                Gesture::Move([40.0, 20.0]),
                Gesture::Move([45.0, 20.0]),
                Gesture::Release,
            ]
        );
        assert!(!t.is_active());
    }

    #[test]
    fn a_cancelled_touch_ends_a_drag_and_never_taps() {
        let mut t = Touches::default();
        let out = run(
            &mut t,
            &[
                (1, Phase::Started, [0.0, 0.0]),
                (1, Phase::Cancelled, [0.0, 0.0]),
            ],
        );
        assert!(out.is_empty());
        let out = run(
            &mut t,
            &[
                (2, Phase::Started, [0.0, 0.0]),
                (2, Phase::Moved, [50.0, 0.0]),
                (2, Phase::Cancelled, [60.0, 0.0]),
            ],
        );
        assert_eq!(out.last(), Some(&Gesture::Release));
        assert!(!out.contains(&Gesture::Move([60.0, 0.0])));
        assert!(!t.is_active());
    }

    #[test]
    fn two_fingers_pinch_with_scale_and_centre() {
        let mut t = Touches::default();
        let out = run(
            &mut t,
            &[
                (1, Phase::Started, [100.0, 100.0]),
                (2, Phase::Started, [200.0, 100.0]),
                // Spread: 100 -> 200 apart, about the same centre.
                (2, Phase::Moved, [250.0, 100.0]),
                (1, Phase::Moved, [50.0, 100.0]),
            ],
        );
        // No press: the first finger never acted alone.
        assert!(!out.iter().any(|g| matches!(g, Gesture::Press(_))));
        assert_eq!(out.len(), 2);
        let mut total = 1.0;
        for g in &out {
            let Gesture::Pinch {
                start,
                from,
                to,
                scale,
            } = *g
            else {
                panic!("not a pinch: {g:?}");
            };
            assert_eq!(start, [150.0, 100.0]);
            assert!(scale > 1.0);
            total *= scale;
            // Each step's centre is the midpoint of the fingers.
            assert!(from[1] == 100.0 && to[1] == 100.0);
        }
        assert!((total - 2.0).abs() < 1e-5, "total scale {total}");
        let Gesture::Pinch { to, .. } = out[1] else {
            unreachable!()
        };
        assert_eq!(to, [150.0, 100.0]);
    }

    #[test]
    fn two_fingers_moving_together_pan_without_zoom() {
        let mut t = Touches::default();
        let out = run(
            &mut t,
            &[
                (1, Phase::Started, [0.0, 0.0]),
                (2, Phase::Started, [100.0, 0.0]),
                (1, Phase::Moved, [0.0, 40.0]),
                (2, Phase::Moved, [100.0, 40.0]),
            ],
        );
        // One finger at a time: the steps' scales cancel, their pans add up to the move.
        let (mut scale, mut pan) = (1.0, [0.0, 0.0]);
        let mut last_to = None;
        for g in &out {
            let Gesture::Pinch {
                from, to, scale: s, ..
            } = *g
            else {
                panic!("not a pinch: {g:?}");
            };
            if let Some(prev) = last_to {
                assert_eq!(from, prev, "each step starts where the last ended");
            }
            last_to = Some(to);
            scale *= s;
            pan = [pan[0] + to[0] - from[0], pan[1] + to[1] - from[1]];
        }
        assert_eq!(out.len(), 2);
        assert!((scale - 1.0).abs() < 1e-5, "total scale {scale}");
        assert_eq!(pan, [0.0, 40.0]);
        assert_eq!(last_to, Some([50.0, 40.0]));
    }

    #[test]
    fn a_second_finger_ends_a_drag_then_pinches() {
        let mut t = Touches::default();
        let out = run(
            &mut t,
            &[
                (1, Phase::Started, [0.0, 0.0]),
                (1, Phase::Moved, [20.0, 0.0]),
                (2, Phase::Started, [120.0, 0.0]),
                (2, Phase::Moved, [220.0, 0.0]),
            ],
        );
        assert_eq!(
            out[..3].to_vec(),
            vec![
                Gesture::Press([0.0, 0.0]),
                Gesture::Move([20.0, 0.0]),
                Gesture::Release
            ]
        );
        assert!(matches!(out[3], Gesture::Pinch { scale, .. } if (scale - 2.0).abs() < 1e-6));
    }

    #[test]
    fn after_a_pinch_the_last_finger_does_nothing_until_all_lift() {
        let mut t = Touches::default();
        run(
            &mut t,
            &[
                (1, Phase::Started, [0.0, 0.0]),
                (2, Phase::Started, [100.0, 0.0]),
                (2, Phase::Moved, [150.0, 0.0]),
                (2, Phase::Ended, [150.0, 0.0]),
            ],
        );
        assert!(t.is_active());
        let out = run(
            &mut t,
            &[
                (1, Phase::Moved, [80.0, 80.0]),
                (3, Phase::Started, [10.0, 10.0]),
                (1, Phase::Ended, [80.0, 80.0]),
            ],
        );
        assert!(out.is_empty(), "{out:?}");
        assert!(!t.is_active());
        // And a new finger afterwards taps again.
        let out = run(
            &mut t,
            &[
                (4, Phase::Started, [5.0, 5.0]),
                (4, Phase::Ended, [5.0, 5.0]),
            ],
        );
        assert_eq!(out, vec![Gesture::Press([5.0, 5.0]), Gesture::Release]);
    }

    #[test]
    fn a_third_finger_and_unknown_fingers_are_ignored() {
        let mut t = Touches::default();
        let out = run(
            &mut t,
            &[
                (9, Phase::Moved, [1.0, 1.0]),
                (9, Phase::Ended, [1.0, 1.0]),
                (1, Phase::Started, [0.0, 0.0]),
                (2, Phase::Started, [100.0, 0.0]),
                (3, Phase::Started, [50.0, 50.0]),
                (3, Phase::Moved, [500.0, 500.0]),
            ],
        );
        assert!(out.is_empty(), "{out:?}");
        assert!(t.follows(1) && t.follows(2) && !t.follows(3));
    }

    #[test]
    fn fingers_on_one_spot_and_jumps_give_a_bounded_scale() {
        let mut t = Touches::default();
        let out = run(
            &mut t,
            &[
                (1, Phase::Started, [0.0, 0.0]),
                (2, Phase::Started, [0.5, 0.0]),
                (2, Phase::Moved, [300.0, 0.0]),
                (2, Phase::Moved, [30000.0, 0.0]),
                (2, Phase::Moved, [f32::NAN, 0.0]),
            ],
        );
        assert_eq!(out.len(), 2);
        let scales: Vec<f32> = out
            .iter()
            .map(|g| match g {
                Gesture::Pinch { scale, .. } => *scale,
                _ => panic!(),
            })
            .collect();
        assert_eq!(scales[0], 1.0);
        assert_eq!(scales[1], MAX_STEP_SCALE);
    }
}
