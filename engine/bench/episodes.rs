//! Episodes in a generated house: ObjectNav with HM3D-v2's fixed categories, open-vocabulary
//! ObjectNav (HM3D-OVON-like names and aliases), R2R-like instructions (~30 words) and
//! RxR-like longer multi-segment instructions. Starts are placed far (geodesically) from the
//! goal; instruction episodes carry the dense reference path they were written from.

use super::catalog::{colour_word, lookalikes, objectnav_categories, open_vocabulary};
use super::grid::{NavGrid, densify, polyline_length};
use super::house::House;
use super::rng::SplitMix64;

/// Task families, as they appear in tables.
pub const FAMILY_OBJECTNAV: &str = "objectnav";
pub const FAMILY_OVON: &str = "ovon";
pub const FAMILY_R2R: &str = "r2r";
pub const FAMILY_RXR: &str = "rxr";

#[derive(Debug, Clone)]
pub struct Episode {
    pub family: &'static str,
    /// Short slug for the id: the target or the family.
    pub slug: String,
    pub kind: &'static str,
    pub target: Option<String>,
    pub aliases: Vec<String>,
    pub instruction: Option<String>,
    pub goal: Option<[f64; 2]>,
    pub reference_path: Option<Vec<[f64; 2]>>,
    pub start: [f64; 2],
    pub start_yaw_deg: f64,
    /// Geodesic start-goal distance (metres), ObjectNav to the nearest success-region cell.
    pub geodesic_m: f64,
    pub lookalikes_present: Vec<String>,
    pub description: String,
    /// Storeys of the start and of the goal (0 in a one-storey house).
    pub floors: [usize; 2],
}

/// An instruction route: the landmark it ends at, the standing cell next to it, the start,
/// the dense shortest path and its geodesic length.
struct Route {
    goal_obj: usize,
    goal_cell: usize,
    start: [f64; 2],
    dense: Vec<[f64; 2]>,
    geodesic_m: f64,
}

pub struct EpisodeContext<'a> {
    pub house: &'a House,
    pub grid: &'a NavGrid,
    pub objectnav_success_m: f64,
    pub min_geodesic_m: f64,
    /// Instructions name objects by colour ("the blue sofa"): true for the box world, whose
    /// colours are the scenario's; a furnished model has its own, so it is "the sofa".
    pub colour_words: bool,
}

pub(super) fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

pub(super) fn snap5(p: [f64; 2]) -> [f64; 2] {
    [(p[0] * 20.0).round() / 20.0, (p[1] * 20.0).round() / 20.0]
}

impl EpisodeContext<'_> {
    pub(super) fn free_cells(&self) -> impl Iterator<Item = usize> + '_ {
        (0..self.grid.len()).filter(|&i| self.grid.is_free(i))
    }

    /// A start far from the goal field: among reachable cells outside `avoid_room`, pick one
    /// at least `min_geodesic_m` away, else among the farthest fifth.
    pub(super) fn pick_start(
        &self,
        rng: &mut SplitMix64,
        field: &[f64],
        avoid_room: &[usize],
    ) -> Option<(usize, f64)> {
        let reach: Vec<(usize, f64)> = self
            .free_cells()
            .filter(|&i| field[i].is_finite())
            .filter(|&i| {
                self.house
                    .room_at(self.grid.centre_of(i))
                    .is_some_and(|r| !avoid_room.contains(&r))
            })
            .map(|i| (i, field[i]))
            .collect();
        let far: Vec<(usize, f64)> = reach
            .iter()
            .copied()
            .filter(|&(_, d)| d >= self.min_geodesic_m)
            .collect();
        if let Some(&pick) = rng.pick(&far) {
            return Some(pick);
        }
        let mut sorted = reach;
        sorted.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cmp(&b.0)));
        let top = &sorted[..sorted.len().div_ceil(5)];
        rng.pick(top).copied()
    }

    pub(super) fn yaw(rng: &mut SplitMix64) -> f64 {
        (rng.index(12) as f64) * 30.0 - 180.0
    }

    fn lookalikes_of(&self, canon: &str) -> Vec<String> {
        let mut out: Vec<String> = lookalikes(canon)
            .iter()
            .filter(|l| self.house.objects.iter().any(|o| o.category == **l))
            .map(|l| l.to_string())
            .collect();
        out.dedup();
        out
    }

    /// ObjectNav to every instance of `canon`: success region = free cells within the
    /// success distance of an instance's centre (shrunk 10% so the start-goal length is an
    /// honest upper bound of what a successful agent walks).
    fn objectnav(
        &self,
        rng: &mut SplitMix64,
        family: &'static str,
        name: &str,
        canon: &str,
    ) -> Option<Episode> {
        let reach = self.objectnav_success_m * 0.9;
        let goals: Vec<[f64; 2]> = self
            .house
            .objects
            .iter()
            .filter(|o| o.category == canon)
            .map(|o| o.at)
            .collect();
        let sources: Vec<usize> = self
            .free_cells()
            .filter(|&i| {
                goals
                    .iter()
                    .any(|g| dist(self.grid.centre_of(i), *g) <= reach)
            })
            .collect();
        if sources.is_empty() {
            return None;
        }
        let field = self.grid.distance_field(&sources);
        let goal_rooms: Vec<usize> = goals
            .iter()
            .filter_map(|g| self.house.room_at(*g))
            .collect();
        let (start, geodesic_m) = self.pick_start(rng, &field, &goal_rooms)?;
        let lookalikes_present = self.lookalikes_of(canon);
        let aliases = if name == canon {
            Vec::new()
        } else {
            vec![canon.to_string()]
        };
        let start_room = self
            .house
            .room_at(self.grid.centre_of(start))
            .map(|r| self.house.rooms[r].name.clone());
        let description = format!(
            "Find the {name} ({n} instance{s} of '{canon}'); start in the {room}, geodesic {geodesic_m:.2} m{look}.",
            n = goals.len(),
            s = if goals.len() == 1 { "" } else { "s" },
            room = start_room.unwrap_or_default(),
            look = if lookalikes_present.is_empty() {
                String::new()
            } else {
                format!("; look-alikes present: {}", lookalikes_present.join(", "))
            },
        );
        Some(Episode {
            family,
            slug: name.replace(' ', "-"),
            kind: "objectnav",
            target: Some(name.to_string()),
            aliases,
            instruction: None,
            goal: None,
            reference_path: None,
            start: snap5(self.grid.centre_of(start)),
            start_yaw_deg: Self::yaw(rng),
            geodesic_m,
            lookalikes_present,
            description,
            floors: [0, 0],
        })
    }

    pub fn objectnav_v2(&self, rng: &mut SplitMix64) -> Option<Episode> {
        let mut present: Vec<&str> = objectnav_categories()
            .iter()
            .copied()
            .filter(|c| self.house.objects.iter().any(|o| o.category == *c))
            .collect();
        rng.shuffle(&mut present);
        present
            .iter()
            .find_map(|c| self.objectnav(rng, FAMILY_OBJECTNAV, c, c))
    }

    pub fn objectnav_open_vocabulary(&self, rng: &mut SplitMix64) -> Option<Episode> {
        let mut names: Vec<(&str, &str)> = open_vocabulary()
            .iter()
            .copied()
            .filter(|(_, canon)| self.house.objects.iter().any(|o| o.category == *canon))
            .collect();
        rng.shuffle(&mut names);
        names
            .iter()
            .find_map(|(name, canon)| self.objectnav(rng, FAMILY_OVON, name, canon))
    }

    /// Shortest route from `from` to `to` as simplified waypoints.
    pub(super) fn route(&self, from: [f64; 2], to: usize) -> Option<Vec<[f64; 2]>> {
        let field = self.grid.distance_field(&[to]);
        let start = self.grid.index_of(from)?;
        let cells = self.grid.descend(&field, start)?;
        let mut pts = self.grid.simplify(&cells);
        if let Some(first) = pts.first_mut() {
            *first = from;
        }
        Some(pts)
    }

    /// A free cell in `room` about 0.5-0.9 m from object `obj`'s footprint: where an
    /// instruction says "stop next to the ...".
    pub(super) fn stand_next_to(&self, obj: usize) -> Option<usize> {
        let o = &self.house.objects[obj];
        let fp = o.footprint();
        self.free_cells()
            .filter(|&i| self.house.room_at(self.grid.centre_of(i)) == Some(o.room))
            .map(|i| (i, fp.distance(self.grid.centre_of(i))))
            .filter(|&(_, d)| (0.25..=0.9).contains(&d))
            .min_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)))
            .map(|(i, _)| i)
    }

    pub(super) fn phrase(&self, obj: usize) -> String {
        let o = &self.house.objects[obj];
        if self.colour_words {
            format!("the {} {}", colour_word(o.color), o.category)
        } else {
            format!("the {}", o.category)
        }
    }

    /// Rooms visited along a densified path, with the index where each is entered.
    pub(super) fn room_sequence(&self, dense: &[[f64; 2]]) -> Vec<(usize, usize)> {
        let mut seq: Vec<(usize, usize)> = Vec::new();
        for (k, p) in dense.iter().enumerate() {
            if let Some(r) = self.house.room_at(*p)
                && seq.last().is_none_or(|&(last, _)| last != r)
            {
                seq.push((r, k));
            }
        }
        seq
    }

    /// A landmark near the path inside `room` (not `except`), and whether it is on the left.
    pub(super) fn passing_landmark(
        &self,
        room: usize,
        dense: &[[f64; 2]],
        except: usize,
    ) -> Option<(usize, bool)> {
        let mut best: Option<(f64, usize, bool)> = None;
        for (idx, o) in self.house.objects.iter().enumerate() {
            if o.room != room || idx == except {
                continue;
            }
            for w in dense.windows(2) {
                let d = o.footprint().distance(w[0]);
                if d < 1.3 && best.is_none_or(|(bd, _, _)| d < bd) {
                    let dir = [w[1][0] - w[0][0], w[1][1] - w[0][1]];
                    let to = [o.at[0] - w[0][0], o.at[1] - w[0][1]];
                    best = Some((d, idx, dir[0] * to[1] - dir[1] * to[0] > 0.0));
                }
            }
        }
        best.map(|(_, i, left)| (i, left))
    }

    fn turn_word(before: [f64; 2], at: [f64; 2], after: [f64; 2]) -> &'static str {
        let d1 = [at[0] - before[0], at[1] - before[1]];
        let d2 = [after[0] - at[0], after[1] - at[1]];
        let ang = (d1[0] * d2[1] - d1[1] * d2[0])
            .atan2(d1[0] * d2[0] + d1[1] * d2[1])
            .to_degrees();
        if ang > 35.0 {
            "turn left"
        } else if ang < -35.0 {
            "turn right"
        } else {
            "continue straight"
        }
    }

    pub(super) fn initial_turn(yaw_deg: f64, from: [f64; 2], to: [f64; 2]) -> &'static str {
        let heading = (to[1] - from[1]).atan2(to[0] - from[0]).to_degrees();
        let mut rel = heading - yaw_deg;
        while rel > 180.0 {
            rel -= 360.0;
        }
        while rel <= -180.0 {
            rel += 360.0;
        }
        if rel.abs() > 135.0 {
            "Turn around and "
        } else if rel > 45.0 {
            "Turn left and "
        } else if rel < -45.0 {
            "Turn right and "
        } else {
            ""
        }
    }

    /// Segment sentences for a route: one per room entered after the first.
    pub(super) fn describe_route(
        &self,
        dense: &[[f64; 2]],
        goal_obj: usize,
        verbose: bool,
    ) -> Vec<String> {
        let seq = self.room_sequence(dense);
        let mut out = Vec::new();
        for w in seq.windows(2) {
            let (room, k) = w[1];
            let before = dense[k.saturating_sub(3)];
            let after = dense[(k + 2).min(dense.len() - 1)];
            let turn = Self::turn_word(before, dense[k], after);
            let name = self.house.rooms[room].words();
            let pass = self.passing_landmark(room, &dense[k..], goal_obj);
            let s = match (pass, verbose) {
                (Some((o, left)), true) => format!(
                    "go through the doorway into the {name} and {turn}; you will pass {} on your {}",
                    self.phrase(o),
                    if left { "left" } else { "right" }
                ),
                (Some((o, _)), false) => {
                    format!("{turn} into the {name}, walking past {}", self.phrase(o))
                }
                (None, true) => format!("go through the doorway into the {name} and {turn}"),
                (None, false) => format!("{turn} into the {name}"),
            };
            out.push(s);
        }
        out
    }

    /// R2R-like: one route to a landmark in another room.
    pub fn r2r(&self, rng: &mut SplitMix64) -> Option<Episode> {
        let Route {
            goal_obj,
            goal_cell,
            start,
            dense,
            geodesic_m,
        } = self.instruction_route(rng, 1)?;
        let start_room = self.house.room_at(start)?;
        let yaw = Self::yaw(rng);
        let first = Self::initial_turn(yaw, start, dense[1.min(dense.len() - 1)]);
        let exit_pass = self.passing_landmark(start_room, &dense, goal_obj);
        let mut text = format!(
            "{first}walk out of the {}",
            self.house.rooms[start_room].words()
        );
        if let Some((o, _)) = exit_pass {
            text.push_str(&format!(" past {}", self.phrase(o)));
        }
        let segments = self.describe_route(&dense, goal_obj, false);
        for s in &segments {
            text.push_str(", ");
            text.push_str(s);
        }
        text.push_str(&format!(" and stop next to {}.", self.phrase(goal_obj)));
        let text = capitalise(&text);
        self.instruction_episode(FAMILY_R2R, text, goal_cell, start, yaw, dense, geodesic_m)
    }

    /// RxR-like: longer, multi-segment (first visit a landmark in the start room, then cross
    /// as many rooms as the house allows), with more detail per segment.
    pub fn rxr(&self, rng: &mut SplitMix64) -> Option<Episode> {
        let Route {
            goal_obj,
            goal_cell,
            start,
            dense: direct,
            geodesic_m,
        } = self.instruction_route(rng, 2)?;
        let start_room = self.house.room_at(start)?;
        // A via landmark in the start room makes the route two explicit segments.
        let via = self
            .house
            .objects
            .iter()
            .enumerate()
            .filter(|(i, o)| o.room == start_room && *i != goal_obj && dist(o.at, start) > 1.0)
            .map(|(i, _)| i)
            .collect::<Vec<_>>();
        let yaw = Self::yaw(rng);
        let room_words = self.house.rooms[start_room].words();
        let mut sentences = vec![format!(
            "You are starting in the {room_words}{}.",
            if self.house.rooms[start_room].room_type == "hallway" {
                " of the house"
            } else {
                ""
            }
        )];
        let mut dense = direct.clone();
        if let Some(&v) = rng.pick(&via)
            && let Some(via_cell) = self.stand_next_to(v)
            && let Some(leg1) = self.route(start, via_cell)
            && let Some(leg2) = self.route(self.grid.centre_of(via_cell), goal_cell)
        {
            let leg1 = densify(&leg1, 0.75);
            let leg2 = densify(&leg2, 0.75);
            let first = Self::initial_turn(yaw, start, leg1[1.min(leg1.len() - 1)]);
            sentences.push(capitalise(&format!(
                "{first}walk over to {} and stand next to it for a moment.",
                self.phrase(v)
            )));
            sentences.push(
                "From there, head towards the doorway that leads out of this room.".to_string(),
            );
            dense = leg1;
            dense.extend_from_slice(&leg2[1..]);
        } else {
            let first = Self::initial_turn(yaw, start, direct[1.min(direct.len() - 1)]);
            sentences.push(capitalise(&format!(
                "{first}head for the doorway that leads out of the {room_words}."
            )));
        }
        for s in self.describe_route(&dense, goal_obj, true) {
            sentences.push(format!("{}.", capitalise(&s)));
        }
        let goal_room = self.house.rooms[self.house.objects[goal_obj].room].words();
        sentences.push(format!(
            "Keep walking through the {goal_room} until you reach {}, then stop right next to it. That is the end of the route.",
            self.phrase(goal_obj)
        ));
        let text = sentences.join(" ");
        self.instruction_episode(FAMILY_RXR, text, goal_cell, start, yaw, dense, geodesic_m)
    }

    /// A route to a landmark in another room. Prefers goal rooms at least `min_doors` door
    /// hops from the start room, then longer routes.
    fn instruction_route(&self, rng: &mut SplitMix64, min_doors: usize) -> Option<Route> {
        let mut landmarks: Vec<usize> = (0..self.house.objects.len()).collect();
        rng.shuffle(&mut landmarks);
        let mut best: Option<(Route, usize)> = None;
        for &obj in landmarks.iter().take(8) {
            let Some(goal_cell) = self.stand_next_to(obj) else {
                continue;
            };
            let field = self.grid.distance_field(&[goal_cell]);
            let goal_room = self.house.objects[obj].room;
            let Some((start_cell, geo)) = self.pick_start(rng, &field, &[goal_room]) else {
                continue;
            };
            let start = snap5(self.grid.centre_of(start_cell));
            let Some(route) = self.route(start, goal_cell) else {
                continue;
            };
            let dense = densify(&route, 0.75);
            let hops = self.room_sequence(&dense).len().saturating_sub(1);
            let better = best.as_ref().is_none_or(|(b, b_hops)| {
                hops.min(min_doors) > (*b_hops).min(min_doors)
                    || (hops.min(min_doors) == (*b_hops).min(min_doors) && geo > b.geodesic_m)
            });
            if better {
                let route = Route {
                    goal_obj: obj,
                    goal_cell,
                    start,
                    dense,
                    geodesic_m: geo,
                };
                best = Some((route, hops));
            }
            if hops >= min_doors && geo >= self.min_geodesic_m {
                break;
            }
        }
        let (mut route, _) = best?;
        // The any-angle length of the simplified path is the better geodesic estimate.
        route.geodesic_m = polyline_length(&route.dense).min(route.geodesic_m);
        Some(route)
    }

    #[allow(clippy::too_many_arguments)]
    fn instruction_episode(
        &self,
        family: &'static str,
        text: String,
        goal_cell: usize,
        start: [f64; 2],
        yaw: f64,
        dense: Vec<[f64; 2]>,
        geodesic_m: f64,
    ) -> Option<Episode> {
        let goal = snap5(self.grid.centre_of(goal_cell));
        let mut path: Vec<[f64; 2]> = dense.iter().map(|p| [round2(p[0]), round2(p[1])]).collect();
        if let Some(last) = path.last_mut() {
            *last = goal;
        }
        let words = text.split_whitespace().count();
        let description = format!(
            "{} instruction ({words} words), {} reference waypoints, geodesic {geodesic_m:.2} m.",
            family.to_uppercase(),
            path.len()
        );
        Some(Episode {
            family,
            slug: family.to_string(),
            kind: "instruction",
            target: None,
            aliases: Vec::new(),
            instruction: Some(text),
            goal: Some(goal),
            reference_path: Some(path),
            start,
            start_yaw_deg: yaw,
            geodesic_m,
            lookalikes_present: Vec::new(),
            description,
            floors: [0, 0],
        })
    }
}

fn round2(v: f64) -> f64 {
    (v * 100.0).round() / 100.0
}

pub(super) fn capitalise(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_uppercase().chain(c).collect(),
        None => String::new(),
    }
}
