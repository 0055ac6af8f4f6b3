// User tool: distance and bearing from the agent to a world point, so a planner can say
// "the door is 2.1 m away, 40 degrees to the left" without doing trigonometry itself.
// `h` is a read-only view (pose, steps, task, latest observation); a tool cannot call
// other tools, move the agent or stop.

fn spec() {
    #{
        name: "bearing_to",
        description: "Distance (m) and bearing (degrees, positive = to the left) from the agent to a world point [x, y].",
        parameters: #{
            type: "object",
            properties: #{
                target: #{ type: "array", items: #{ type: "number" }, minItems: 2, maxItems: 2 }
            },
            required: ["target"],
            additionalProperties: false
        }
    }
}

fn run(h, args) {
    let p = h.pose();
    let dx = args.target[0].to_float() - p.x;
    let dy = args.target[1].to_float() - p.y;
    let bearing = (atan(dy, dx) - p.yaw_deg.to_radians()).to_degrees();
    // Normalise to (-180, 180].
    while bearing > 180.0 { bearing -= 360.0; }
    while bearing <= -180.0 { bearing += 360.0; }
    let side = if bearing.abs() <= 45.0 { "ahead" }
        else if bearing.abs() >= 135.0 { "behind" }
        else if bearing > 0.0 { "left" } else { "right" };
    #{
        measurements: #{
            distance_m: hypot(dx, dy),
            bearing_deg: bearing,
            side: side
        }
    }
}
