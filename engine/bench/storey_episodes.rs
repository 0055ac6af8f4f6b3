//! Episodes in a two-storey house, crossing floors or not: ObjectNav and open-vocabulary
//! ObjectNav to a category on the other floor ("find the toilet", which is upstairs) or on
//! the start's, and R2R-/RxR-like routes up or down the stairs ("go up the stairs and stop
//! next to the bed"). Same-floor instruction episodes are the one-storey generator's, run on
//! that floor's grid.
//!
//! Geodesics are floor legs on each storey's 2-D grid (the stair's boxes, or the stairwell
//! and its railing, are obstacles there) to the stair's foot or from its top, plus the
//! stair's own 3-D length (hypot(run, rise) per flight, plus the landing of an L). The
//! oracle measures the real one on the world's height field; this is the generator's
//! estimate, close to it by construction.

use super::catalog::{lookalikes, objectnav_categories, open_vocabulary};
use super::episodes::{
    Episode, EpisodeContext, FAMILY_OBJECTNAV, FAMILY_OVON, capitalise, dist, snap5,
};
use super::grid::{NavGrid, densify, polyline_length};
use super::rng::SplitMix64;
use super::storey_routes::{CrossRoute, floor_name};
use super::storeys::StoreyedHouse;

pub struct FloorsContext<'a> {
    pub house: &'a StoreyedHouse,
    /// The one-storey episode context of each floor (its grid knows the stair).
    pub floors: [EpisodeContext<'a>; 2],
    /// The stair's end cell on each floor (foot below, top above).
    pub ends: [usize; 2],
    /// Distance of every cell of a floor to the stair's end there, metres.
    pub from_end: [Vec<f64>; 2],
    /// From the foot cell to the top cell: the flat bits to the steps and the stair in 3-D.
    pub stair_m: f64,
}

impl<'a> FloorsContext<'a> {
    pub fn new(
        house: &'a StoreyedHouse,
        grids: &'a [NavGrid; 2],
        objectnav_success_m: f64,
        min_geodesic_m: f64,
        colour_words: bool,
    ) -> Option<Self> {
        let ctx = |k: usize| EpisodeContext {
            house: &house.floors[k],
            grid: &grids[k],
            objectnav_success_m,
            min_geodesic_m,
            colour_words,
        };
        let end = |k: usize| {
            grids[k]
                .index_of(house.stair_end(k))
                .filter(|&i| grids[k].is_free(i))
        };
        let ends = [end(0)?, end(1)?];
        let line = house.stair.walking_line();
        let stair_m = dist(grids[0].centre_of(ends[0]), line[0])
            + house.stair.length_3d_m()
            + dist(*line.last()?, grids[1].centre_of(ends[1]));
        Some(Self {
            house,
            from_end: [
                grids[0].distance_field(&[ends[0]]),
                grids[1].distance_field(&[ends[1]]),
            ],
            floors: [ctx(0), ctx(1)],
            ends,
            stair_m,
        })
    }

    pub fn grid(&self, k: usize) -> &NavGrid {
        self.floors[k].grid
    }

    /// Whether cell `i` of floor `k` is free and reachable.
    fn reachable(&self, k: usize, i: usize) -> bool {
        self.grid(k).is_free(i) && self.from_end[k][i].is_finite()
    }

    /// Among `(cell, geodesic)` candidates, one at least the minimum geodesic away, else one
    /// of the farthest fifth.
    fn pick_far(&self, rng: &mut SplitMix64, mut cands: Vec<(usize, f64)>) -> Option<(usize, f64)> {
        let far: Vec<(usize, f64)> = cands
            .iter()
            .copied()
            .filter(|&(_, d)| d >= self.floors[0].min_geodesic_m)
            .collect();
        if let Some(&pick) = rng.pick(&far) {
            return Some(pick);
        }
        cands.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cmp(&b.0)));
        let top = &cands[..cands.len().div_ceil(5)];
        rng.pick(top).copied()
    }

    fn lookalikes_of(&self, canon: &str) -> Vec<String> {
        lookalikes(canon)
            .iter()
            .filter(|l| {
                self.house
                    .floors
                    .iter()
                    .any(|f| f.objects.iter().any(|o| o.category == **l))
            })
            .map(|l| l.to_string())
            .collect()
    }

    /// ObjectNav to every instance of `canon` on both floors. `cross`: the category is only
    /// on the other floor, so the way leads over the stairs; else the nearest instance is on
    /// the start's floor.
    fn objectnav(
        &self,
        rng: &mut SplitMix64,
        family: &'static str,
        name: &str,
        canon: &str,
        cross: bool,
    ) -> Option<Episode> {
        let success = self.floors[0].objectnav_success_m;
        let reach = success * 0.9;
        let goals: [Vec<[f64; 2]>; 2] = [0, 1].map(|k| {
            self.house.floors[k]
                .objects
                .iter()
                .filter(|o| o.category == canon)
                .map(|o| o.at)
                .collect()
        });
        let starts: Vec<usize> = (0..2)
            .filter(|&a| {
                if cross {
                    goals[a].is_empty() && !goals[1 - a].is_empty()
                } else {
                    !goals[a].is_empty()
                }
            })
            .collect();
        let a = *rng.pick(&starts)?;
        let b = 1 - a;
        let own: [Vec<f64>; 2] = [0, 1].map(|k| {
            let g = self.grid(k);
            let sources: Vec<usize> = (0..g.len())
                .filter(|&i| {
                    g.is_free(i) && goals[k].iter().any(|p| dist(g.centre_of(i), *p) <= reach)
                })
                .collect();
            g.distance_field(&sources)
        });
        let tail = self.stair_m + own[b][self.ends[b]];
        let goal_rooms: Vec<usize> = goals[a]
            .iter()
            .filter_map(|p| self.house.floors[a].room_at(*p))
            .collect();
        let all_goals: Vec<[f64; 2]> = goals.concat();
        let g = self.grid(a);
        let cands: Vec<(usize, f64)> = (0..g.len())
            .filter(|&i| self.reachable(a, i))
            .filter(|&i| {
                self.house.floors[a]
                    .room_at(g.centre_of(i))
                    .is_some_and(|r| !goal_rooms.contains(&r))
            })
            .filter_map(|i| {
                let via = self.from_end[a][i] + tail;
                let here = own[a][i];
                // A start right below (or above) an instance is no test of the stairs.
                let clear = all_goals
                    .iter()
                    .all(|p| dist(g.centre_of(i), *p) > success + 1.0);
                match cross {
                    true => (clear && via.is_finite()).then_some((i, via)),
                    false => (here.is_finite() && here <= via).then_some((i, here)),
                }
            })
            .collect();
        let (start, geodesic_m) = self.pick_far(rng, cands)?;
        let start_at = g.centre_of(start);
        let goal_floor = if cross { b } else { a };
        let lookalikes_present = self.lookalikes_of(canon);
        let room = self.house.floors[a]
            .room_at(start_at)
            .map(|r| self.house.floors[a].rooms[r].name.clone())
            .unwrap_or_default();
        let count = |k: usize| goals[k].len();
        let description = format!(
            "Find the {name} ({n0} instance{s0} of '{canon}' on floor 0, {n1} on floor 1); start on {sf} in the {room}, target on {gf}{how}, geodesic {geodesic_m:.2} m{look}.",
            n0 = count(0),
            s0 = if count(0) == 1 { "" } else { "s" },
            n1 = count(1),
            sf = floor_name(a),
            gf = floor_name(goal_floor),
            how = if cross {
                if a == 0 {
                    ", up the stairs"
                } else {
                    ", down the stairs"
                }
            } else {
                ""
            },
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
            aliases: if name == canon {
                Vec::new()
            } else {
                vec![canon.to_string()]
            },
            instruction: None,
            goal: None,
            reference_path: None,
            start: snap5(start_at),
            start_yaw_deg: EpisodeContext::yaw(rng),
            geodesic_m,
            lookalikes_present,
            description,
            floors: [a, goal_floor],
        })
    }

    fn present(&self, canon: &str) -> bool {
        self.house
            .floors
            .iter()
            .any(|f| f.objects.iter().any(|o| o.category == canon))
    }

    pub fn objectnav_v2(&self, rng: &mut SplitMix64, cross: bool) -> Option<Episode> {
        let mut cats: Vec<&str> = objectnav_categories()
            .iter()
            .copied()
            .filter(|c| self.present(c))
            .collect();
        rng.shuffle(&mut cats);
        cats.iter()
            .find_map(|c| self.objectnav(rng, FAMILY_OBJECTNAV, c, c, cross))
    }

    pub fn objectnav_open_vocabulary(&self, rng: &mut SplitMix64, cross: bool) -> Option<Episode> {
        let mut names: Vec<(&str, &str)> = open_vocabulary()
            .iter()
            .copied()
            .filter(|(_, canon)| self.present(canon))
            .collect();
        rng.shuffle(&mut names);
        names
            .iter()
            .find_map(|(n, c)| self.objectnav(rng, FAMILY_OVON, n, c, cross))
    }

    /// A route from floor `a` over the stairs to a landmark on the other floor: the start far
    /// from the goal in plan too (more than the instruction success distance plus a metre),
    /// outside the stair's room when the floor allows; goals outside the arrival room first.
    pub fn cross_route(&self, rng: &mut SplitMix64, a: usize) -> Option<CrossRoute> {
        let b = 1 - a;
        let mut landmarks: Vec<usize> = (0..self.house.floors[b].objects.len()).collect();
        rng.shuffle(&mut landmarks);
        let mut fallback = None;
        for &obj in landmarks.iter().take(8) {
            let Some(goal_cell) = self.floors[b].stand_next_to(obj) else {
                continue;
            };
            let field = self.grid(b).distance_field(&[goal_cell]);
            let tail = field[self.ends[b]];
            if !tail.is_finite() {
                continue;
            }
            let goal_at = self.grid(b).centre_of(goal_cell);
            let g = self.grid(a);
            let far: Vec<usize> = (0..g.len())
                .filter(|&i| self.reachable(a, i) && dist(g.centre_of(i), goal_at) > 4.0)
                .collect();
            let away: Vec<usize> = far
                .iter()
                .copied()
                .filter(|&i| {
                    self.house.floors[a]
                        .room_at(g.centre_of(i))
                        .is_some_and(|r| r != self.house.stair_rooms[a])
                })
                .collect();
            let Some(&start_cell) = rng.pick(if away.is_empty() { &far } else { &away }) else {
                continue;
            };
            let start = snap5(g.centre_of(start_cell));
            let Some(leg0) = self.floors[a].route(start, self.ends[a]) else {
                continue;
            };
            let Some(leg1) = self.floors[b].route(self.grid(b).centre_of(self.ends[b]), goal_cell)
            else {
                continue;
            };
            let geodesic_m = polyline_length(&leg0) + self.stair_m + polyline_length(&leg1);
            let route = CrossRoute {
                from: a,
                goal_obj: obj,
                goal: snap5(goal_at),
                start,
                legs: [densify(&leg0, 0.75), densify(&leg1, 0.75)],
                geodesic_m,
            };
            if self.house.floors[b].objects[obj].room != self.house.stair_rooms[b] {
                return Some(route);
            }
            fallback.get_or_insert(route);
        }
        fallback
    }

    /// The dense reference path of a cross-floor route: the first leg, the stair's walking
    /// line (reversed going down), the second leg; `[x, y]` only, both floors in one plane.
    pub fn dense_path(&self, route: &CrossRoute) -> Vec<[f64; 2]> {
        let mut line = self.house.stair.walking_line();
        if route.from == 1 {
            line.reverse();
        }
        let mut pts = route.legs[0].clone();
        pts.extend(line);
        pts.extend_from_slice(&route.legs[1]);
        let mut path: Vec<[f64; 2]> = densify(&pts, 0.75)
            .iter()
            .map(|p| {
                [
                    (p[0] * 100.0).round() / 100.0,
                    (p[1] * 100.0).round() / 100.0,
                ]
            })
            .collect();
        path.dedup();
        if let Some(last) = path.last_mut() {
            *last = route.goal;
        }
        path
    }

    /// An instruction episode from a cross-floor route and its text.
    pub fn cross_episode(
        &self,
        family: &'static str,
        route: &CrossRoute,
        text: String,
        yaw: f64,
    ) -> Episode {
        let path = self.dense_path(route);
        let words = text.split_whitespace().count();
        let description = format!(
            "{} instruction ({words} words), {} reference waypoints, from {} {} the stairs to {}, geodesic {:.2} m.",
            family.to_uppercase(),
            path.len(),
            floor_name(route.from),
            if route.from == 0 { "up" } else { "down" },
            floor_name(1 - route.from),
            route.geodesic_m
        );
        Episode {
            family,
            slug: family.to_string(),
            kind: "instruction",
            target: None,
            aliases: Vec::new(),
            instruction: Some(capitalise(&text)),
            goal: Some(route.goal),
            reference_path: Some(path),
            start: route.start,
            start_yaw_deg: yaw,
            geodesic_m: route.geodesic_m,
            lookalikes_present: Vec::new(),
            description,
            floors: [route.from, 1 - route.from],
        }
    }
}
