//! Range checks of the `config:` section: every field against its bound in
//! [`bounds::CONFIG`], then the rules that tie fields together (and to the world's size);
//! and of every number of a planner block or `--planner-config` file against
//! [`bounds::PLANNER`].

use serde_json::Value;

use super::bounds;
use super::fit::world_extent_m;
use super::options::PlannerSpec;
use super::spec::Scenario;
use super::validate::Checker;

impl Checker {
    pub(super) fn config(&mut self, s: &Scenario) {
        let Ok(value) = serde_json::to_value(&s.config) else {
            self.issue("config", "cannot be represented as numbers");
            return;
        };
        let mut all_in_range = true;
        self.config_leaves(&value, "config", &mut all_in_range);
        if all_in_range {
            self.config_rules(s);
        }
    }

    fn config_leaves(&mut self, value: &Value, path: &str, all_in_range: &mut bool) {
        match value {
            Value::Object(map) => {
                for (key, v) in map {
                    self.config_leaves(v, &format!("{path}.{key}"), all_in_range);
                }
            }
            // Named choices (sim.renderer) are enums and switches (map.climb_steps) booleans,
            // both checked when the YAML is parsed.
            Value::String(_) | Value::Bool(_) => {}
            leaf => {
                let Some(bound) = bounds::config_bound(path) else {
                    self.issue(path, "has no bound defined (engine/scenario/bounds.rs)");
                    *all_in_range = false;
                    return;
                };
                // Non-finite floats serialize as null.
                let number = leaf.as_f64().unwrap_or(f64::NAN);
                *all_in_range &= self.within(path, number, bound.range, bound.unit);
            }
        }
    }

    /// Every number of a planner block (`prefix` `planner.`) or `--planner-config` file (no
    /// prefix), its roles' included, against its bound; a number with no bound is refused
    /// too, so a new field cannot slip past the table.
    pub(super) fn planner_numbers(&mut self, p: &PlannerSpec, prefix: &str) {
        let Ok(Value::Object(top)) = serde_json::to_value(p) else {
            self.issue(
                prefix.trim_end_matches('.'),
                "cannot be represented as numbers",
            );
            return;
        };
        for (key, v) in &top {
            if key == "roles" {
                let Value::Object(roles) = v else { continue };
                for (role, fields) in roles {
                    let Value::Object(fields) = fields else {
                        continue;
                    };
                    for (k, v) in fields {
                        let role_key = bounds::PLANNER_ROLE_KEYS.contains(&k.as_str());
                        self.planner_number(&format!("{prefix}roles.{role}.{k}"), k, v, role_key);
                    }
                }
            } else {
                self.planner_number(&format!("{prefix}{key}"), key, v, true);
            }
        }
    }

    fn planner_number(&mut self, path: &str, key: &str, value: &Value, allowed: bool) {
        // Names, choices and switches are checked elsewhere; non-finite floats serialize
        // as null and are numbers out of every range.
        if !(value.is_number() || value.is_null()) {
            return;
        }
        let bound = bounds::planner_bound(key).filter(|_| allowed);
        let Some(bound) = bound else {
            self.issue(path, "has no bound defined (engine/scenario/bounds.rs)");
            return;
        };
        let number = value.as_f64().unwrap_or(f64::NAN);
        self.within(path, number, bound.range, bound.unit);
    }

    /// Rules between fields; each assumes its fields passed their own ranges.
    fn config_rules(&mut self, s: &Scenario) {
        let sim = &s.config.sim;
        let map = &s.config.map;
        let per_view = bounds::TURN_DIVIDES_DEG / sim.turn_deg;
        if (per_view - per_view.round()).abs() > 1e-9 {
            self.issue(
                "config.sim.turn_deg",
                format!(
                    "must divide {} (a four-view observation turns {} / turn_deg times per view), got {}",
                    bounds::TURN_DIVIDES_DEG,
                    bounds::TURN_DIVIDES_DEG,
                    sim.turn_deg
                ),
            );
        }
        if sim.depth_min_m >= sim.depth_max_m {
            self.issue(
                "config.sim.depth_min_m",
                format!(
                    "must be below depth_max_m {}, got {}",
                    sim.depth_max_m, sim.depth_min_m
                ),
            );
        }
        if map.obstacle_min_height_m >= map.obstacle_max_height_m {
            self.issue(
                "config.map.obstacle_min_height_m",
                format!(
                    "must be below obstacle_max_height_m {}, got {}",
                    map.obstacle_max_height_m, map.obstacle_min_height_m
                ),
            );
        }
        let radius_cells = (sim.agent_radius_m + map.inflation_margin_m) / map.cell_m;
        if radius_cells > bounds::INFLATION_RADIUS_CELLS_MAX {
            self.issue(
                "config.map.inflation_margin_m",
                format!(
                    "agent_radius_m + inflation_margin_m = {:.2} m is {radius_cells:.0} cells of {} m; at most {} cells (use a coarser cell_m or a smaller margin)",
                    sim.agent_radius_m + map.inflation_margin_m,
                    map.cell_m,
                    bounds::INFLATION_RADIUS_CELLS_MAX
                ),
            );
        }
        if let Some(extent) = world_extent_m(&s.world)
            && extent.iter().all(|e| *e <= bounds::WORLD_EXTENT_M)
        {
            let cells = bounds::agent_map_cells(extent, &s.config);
            if cells > bounds::MAP_CELLS_MAX as f64 {
                self.issue(
                    "config.map.cell_m",
                    format!(
                        "the map of this {:.1} x {:.1} m world, with {:.1} m of sensor reach around it, needs {:.0} cells of {} m; at most {} (use a coarser cell_m, a shorter depth_max_m or a smaller world)",
                        extent[0],
                        extent[1],
                        bounds::sensor_reach_m(&s.config),
                        cells,
                        map.cell_m,
                        bounds::MAP_CELLS_MAX
                    ),
                );
            }
        }
    }
}
