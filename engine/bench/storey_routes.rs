//! The words of routes over the stairs: R2R-like ("walk out of the kitchen, turn left into
//! the hallway, go up the stairs, turn right into the bedroom and stop next to the bed") and
//! RxR-like (a sentence per room, the staircase's steps and turn, the floor reached).

use super::episodes::{EpisodeContext, FAMILY_R2R, FAMILY_RXR, capitalise};
use super::rng::SplitMix64;
use super::storey_episodes::FloorsContext;
use crate::scenario::{StairShape, StairTurn};

/// A route from floor `from` over the stairs to landmark `goal_obj` of the other floor.
#[derive(Debug, Clone)]
pub struct CrossRoute {
    pub from: usize,
    pub goal_obj: usize,
    /// The standing spot next to the landmark.
    pub goal: [f64; 2],
    pub start: [f64; 2],
    /// Dense legs: start to the stair's end on `from`; the other end to the goal.
    pub legs: [Vec<[f64; 2]>; 2],
    pub geodesic_m: f64,
}

/// "floor 0 (ground floor)" / "floor 1 (upper floor)".
pub fn floor_name(k: usize) -> &'static str {
    if k == 0 {
        "floor 0 (ground floor)"
    } else {
        "floor 1 (upper floor)"
    }
}

fn floor_words(k: usize) -> &'static str {
    if k == 0 {
        "ground floor"
    } else {
        "upper floor"
    }
}

/// No landmark index (a leg on the floor without the goal).
const NONE: usize = usize::MAX;

impl FloorsContext<'_> {
    fn start_room_words(&self, route: &CrossRoute) -> Option<(String, bool)> {
        let f = &self.house.floors[route.from];
        let r = f.room_at(route.start)?;
        Some((f.rooms[r].words(), r == self.house.stair_rooms[route.from]))
    }

    /// The turn at an L's landing as the walker sees it (the climb's turn, mirrored going
    /// down); None for a straight stair.
    fn landing_turn(&self, going_up: bool) -> Option<&'static str> {
        let s = &self.house.stair.spec;
        if s.shape != StairShape::L {
            return None;
        }
        let left = s.turn.unwrap_or_default() == StairTurn::Left;
        Some(if left == going_up { "left" } else { "right" })
    }

    /// R2R-like over the stairs, from floor `a`.
    pub fn r2r_cross(&self, rng: &mut SplitMix64, a: usize) -> Option<super::episodes::Episode> {
        let route = self.cross_route(rng, a)?;
        let (room, in_stair_room) = self.start_room_words(&route)?;
        let yaw = EpisodeContext::yaw(rng);
        let leg0 = &route.legs[0];
        let first = EpisodeContext::initial_turn(yaw, route.start, leg0[1.min(leg0.len() - 1)]);
        let mut text = if in_stair_room {
            format!("{first}walk to the stairs")
        } else {
            format!("{first}walk out of the {room}")
        };
        for s in self.floors[a].describe_route(leg0, NONE, false) {
            text.push_str(", ");
            text.push_str(&s);
        }
        text.push_str(if a == 0 {
            ", go up the stairs"
        } else {
            ", go down the stairs"
        });
        let b = 1 - a;
        for s in self.floors[b].describe_route(&route.legs[1], route.goal_obj, false) {
            text.push_str(", ");
            text.push_str(&s);
        }
        text.push_str(&format!(
            " and stop next to {}.",
            self.floors[b].phrase(route.goal_obj)
        ));
        Some(self.cross_episode(FAMILY_R2R, &route, text, yaw))
    }

    /// RxR-like over the stairs, from floor `a`: a sentence per room, the staircase, the
    /// floor it reaches, the landmark.
    pub fn rxr_cross(&self, rng: &mut SplitMix64, a: usize) -> Option<super::episodes::Episode> {
        let route = self.cross_route(rng, a)?;
        let (room, in_stair_room) = self.start_room_words(&route)?;
        let b = 1 - a;
        let yaw = EpisodeContext::yaw(rng);
        let leg0 = &route.legs[0];
        let first = EpisodeContext::initial_turn(yaw, route.start, leg0[1.min(leg0.len() - 1)]);
        let mut sentences = vec![format!(
            "You are starting in the {room} on the {}.",
            floor_words(a)
        )];
        sentences.push(capitalise(&if in_stair_room {
            format!(
                "{first}walk over to the {} of the staircase in this room.",
                if a == 0 { "foot" } else { "top" }
            )
        } else {
            format!("{first}head for the doorway that leads out of the {room}.")
        }));
        for s in self.floors[a].describe_route(leg0, NONE, true) {
            sentences.push(format!("{}.", capitalise(&s)));
        }
        let steps = self.house.stair.spec.steps;
        let turn = self
            .landing_turn(a == 0)
            .map(|t| {
                format!(
                    ", turning {t} at the landing {}",
                    if a == 0 { "halfway up" } else { "halfway down" }
                )
            })
            .unwrap_or_default();
        sentences.push(if a == 0 {
            format!(
                "Climb the {steps} steps of the staircase all the way up to the upper floor{turn}."
            )
        } else {
            format!(
                "Go down the {steps} steps of the staircase all the way to the ground floor{turn}."
            )
        });
        let arrival = &self.house.floors[b].rooms[self.house.stair_rooms[b]];
        sentences.push(format!(
            "At the {} you are in the {} of the {}.",
            if a == 0 { "top" } else { "bottom" },
            arrival.words(),
            floor_words(b)
        ));
        for s in self.floors[b].describe_route(&route.legs[1], route.goal_obj, true) {
            sentences.push(format!("{}.", capitalise(&s)));
        }
        let goal_room = self.house.floors[b].objects[route.goal_obj].room;
        sentences.push(format!(
            "Keep walking through the {} until you reach {}, then stop right next to it. That is the end of the route.",
            self.house.floors[b].rooms[goal_room].words(),
            self.floors[b].phrase(route.goal_obj)
        ));
        Some(self.cross_episode(FAMILY_RXR, &route, sentences.join(" "), yaw))
    }
}
