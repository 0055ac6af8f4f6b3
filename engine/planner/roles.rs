//! The five planner roles and their generation settings. Defaults are the paper's
//! (Appendix "Models, Tools, and Generation Settings"); a run may override any of them.

use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// Which function of the single MLLM a call serves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Role {
    /// Instruction -> TODO list.
    Init,
    /// Progress update then one offered action.
    Plan,
    /// Image-region grounding: view + box.
    Ground,
    /// Stop verification: analysis, STOP|CONTINUE, view + box.
    Verify,
    /// Recovery after a failure.
    Recover,
}

impl Role {
    pub const ALL: [Role; 5] = [
        Role::Init,
        Role::Plan,
        Role::Ground,
        Role::Verify,
        Role::Recover,
    ];

    pub fn as_str(&self) -> &'static str {
        match self {
            Role::Init => "init",
            Role::Plan => "plan",
            Role::Ground => "ground",
            Role::Verify => "verify",
            Role::Recover => "recover",
        }
    }
}

impl fmt::Display for Role {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown planner role `{0}` (expected init, plan, ground, verify or recover)")]
pub struct UnknownRole(pub String);

impl FromStr for Role {
    type Err = UnknownRole;

    /// Accepts `grounding` too, the paper's word for the ground role.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.trim().to_ascii_lowercase().as_str() {
            "init" => Ok(Role::Init),
            "plan" => Ok(Role::Plan),
            "ground" | "grounding" => Ok(Role::Ground),
            "verify" => Ok(Role::Verify),
            "recover" => Ok(Role::Recover),
            _ => Err(UnknownRole(s.to_string())),
        }
    }
}

/// Sampling settings of one role.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RoleSettings {
    pub temperature: f64,
    pub max_tokens: u32,
}

/// Settings for every role; `serde(default)` so a config may override only some.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RoleTable {
    pub init: RoleSettings,
    pub plan: RoleSettings,
    pub ground: RoleSettings,
    pub verify: RoleSettings,
    pub recover: RoleSettings,
}

impl Default for RoleTable {
    fn default() -> Self {
        Self {
            init: RoleSettings {
                temperature: 0.7,
                max_tokens: 4096,
            },
            plan: RoleSettings {
                temperature: 0.7,
                max_tokens: 8192,
            },
            verify: RoleSettings {
                temperature: 0.7,
                max_tokens: 8192,
            },
            recover: RoleSettings {
                temperature: 0.7,
                max_tokens: 2048,
            },
            ground: RoleSettings {
                temperature: 0.0,
                max_tokens: 10240,
            },
        }
    }
}

impl RoleTable {
    pub fn get(&self, role: Role) -> RoleSettings {
        match role {
            Role::Init => self.init,
            Role::Plan => self.plan,
            Role::Ground => self.ground,
            Role::Verify => self.verify,
            Role::Recover => self.recover,
        }
    }

    pub fn set(&mut self, role: Role, settings: RoleSettings) {
        match role {
            Role::Init => self.init = settings,
            Role::Plan => self.plan = settings,
            Role::Ground => self.ground = settings,
            Role::Verify => self.verify = settings,
            Role::Recover => self.recover = settings,
        }
    }
}

/// The safe action taken when a role's reply stays invalid after every re-ask:
/// nothing is claimed complete, nothing is stopped, the agent only looks again.
pub fn fallback_for(role: Role) -> serde_json::Value {
    use serde_json::json;
    match role {
        Role::Init => json!({"todos": []}),
        Role::Plan => json!({"todo_updates": [], "action": "observe", "stop": false}),
        Role::Ground => json!({"target_view": null, "bbox_2d": []}),
        Role::Verify => json!({
            "analysis": "fallback: no valid verification reply",
            "decision": "CONTINUE",
            "target_view": null,
            "bbox_2d": []
        }),
        Role::Recover => {
            json!({"action": "observe", "reason": "fallback: no valid recovery reply"})
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_defaults() {
        let t = RoleTable::default();
        assert_eq!(
            (t.get(Role::Init).temperature, t.get(Role::Init).max_tokens),
            (0.7, 4096)
        );
        assert_eq!(t.get(Role::Plan).max_tokens, 8192);
        assert_eq!(t.get(Role::Verify).max_tokens, 8192);
        assert_eq!(t.get(Role::Recover).max_tokens, 2048);
        assert_eq!(
            (
                t.get(Role::Ground).temperature,
                t.get(Role::Ground).max_tokens
            ),
            (0.0, 10240)
        );
    }

    #[test]
    fn partial_override_keeps_other_defaults() {
        let t: RoleTable =
            serde_json::from_str(r#"{"plan": {"temperature": 0.2, "max_tokens": 100}}"#)
                .expect("parse");
        assert_eq!(
            t.plan,
            RoleSettings {
                temperature: 0.2,
                max_tokens: 100
            }
        );
        assert_eq!(t.init, RoleTable::default().init);
    }

    #[test]
    fn role_names_round_trip() {
        for r in Role::ALL {
            assert_eq!(r.as_str().parse::<Role>(), Ok(r));
        }
        assert_eq!("grounding".parse::<Role>(), Ok(Role::Ground));
        assert!("navigate".parse::<Role>().is_err());
    }

    #[test]
    fn fallbacks_pass_their_own_schema() {
        for r in Role::ALL {
            crate::planner::schema::check(r, &fallback_for(r)).expect("fallback must be valid");
        }
    }
}
