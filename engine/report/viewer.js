// HarnessVLN episode viewer. All recorded text is shown with textContent only:
// planner replies and scenario names are data, never markup.
(function () {
  "use strict";
  var data = JSON.parse(document.getElementById("viewer-data").textContent);
  var images = JSON.parse(document.getElementById("viewer-images").textContent);
  var steps = data.steps || [];
  var app = document.getElementById("app");

  function el(tag, cls, text) {
    var e = document.createElement(tag);
    if (cls) e.className = cls;
    if (text !== undefined && text !== null) e.textContent = String(text);
    return e;
  }
  function add(parent, child) { parent.appendChild(child); return child; }
  function fmt(v) {
    if (v === undefined || v === null) return "-";
    if (typeof v === "number") return Number.isInteger(v) ? String(v) : v.toFixed(3);
    if (typeof v === "string") return v;
    return JSON.stringify(v);
  }
  function pretty(v) {
    if (v === undefined || v === null) return "-";
    if (typeof v === "string") return v;
    return JSON.stringify(v, null, 2);
  }
  function kvTable(obj, keys) {
    var t = el("table", "kv");
    (keys || Object.keys(obj || {})).forEach(function (k) {
      if (!obj || !(k in obj)) return;
      var tr = add(t, el("tr"));
      add(tr, el("th", null, k));
      add(tr, el("td", null, fmt(obj[k])));
    });
    return t;
  }
  function section(parent, title, id) {
    var s = add(parent, el("section", "card"));
    if (id) s.id = id;
    add(s, el("h2", null, title));
    return s;
  }

  // Header: run provenance, metrics, notes.
  var header = add(app, el("header"));
  var run = data.run || {};
  // The episode id (an eval worker's run id names its temporary folder).
  add(header, el("h1", null, "Episode " + (data.title || run.run_id || "(no run.json)")));
  var meta = add(header, el("div", "meta"));
  var planner = run.planner ? (run.planner.kind || "") + (run.planner.model ? " / " + run.planner.model : "") : "-";
  add(meta, kvTable({
    scenario: run.scenario_path, planner: planner, seed: run.seed, git_rev: run.git_rev,
    max_steps: run.max_steps, success_distance_m: run.success_distance_m,
    harness: run.harness
  }));
  if (data.metrics) {
    add(meta, kvTable(data.metrics, ["episode_id", "task_kind", "success", "oracle_success", "spl", "ne",
      "ndtw", "steps", "stopped", "failure_category"]));
  }
  if (data.notes && data.notes.length) {
    var notes = add(header, el("ul", "notes"));
    notes.id = "notes";
    data.notes.forEach(function (n) { add(notes, el("li", null, n)); });
  }

  // Controls.
  var controls = add(app, el("div", "controls"));
  var prev = add(controls, el("button", null, "\u2190 prev"));
  var slider = add(controls, el("input"));
  slider.type = "range"; slider.id = "slider"; slider.min = "0";
  slider.max = String(Math.max(steps.length - 1, 0)); slider.value = "0";
  slider.disabled = steps.length === 0;
  var next = add(controls, el("button", null, "next \u2192"));
  var label = add(controls, el("span", "label"));
  add(label, el("span", null, "decision "));
  var decisionNum = add(label, el("b"));
  decisionNum.id = "decision-num";
  var position = add(label, el("span"));
  add(label, el("span", null, "  \u00b7  env step "));
  var stepNum = add(label, el("b"));
  stepNum.id = "step-num";
  var terminal = add(label, el("span", "terminal"));

  // The dashboard, when recorded, gets the full width: its panel text is small.
  var dashCard = section(app, "Dashboard", "dashboard-card");
  dashCard.className = "card wide";
  var main = add(app, el("div", "main"));
  var left = add(main, el("div", "left"));
  var right = add(main, el("div", "right"));

  var dashImg = add(dashCard, el("img", "dashboard"));
  dashImg.id = "dashboard";
  dashImg.alt = "dashboard frame";
  var frameCard = section(left, "RGB frames of this decision", "frame-card");
  var viewBar = add(frameCard, el("div", "views"));
  var prevView = add(viewBar, el("button", null, "\u25c0 view"));
  prevView.id = "prev-view";
  var thumbs = add(viewBar, el("span", "thumbs"));
  var nextView = add(viewBar, el("button", null, "view \u25b6"));
  nextView.id = "next-view";
  var viewLabel = add(viewBar, el("span", "label"));
  viewLabel.id = "view-label";
  var frameWrap = add(frameCard, el("div", "frame-wrap"));
  var frameImg = add(frameWrap, el("img", "frame"));
  frameImg.id = "frame";
  frameImg.alt = "RGB frame of this decision";
  var boxLayer = add(frameWrap, el("div", "boxes"));
  boxLayer.id = "boxes";
  var frameCaption = add(frameCard, el("div", "caption"));
  frameCaption.id = "frame-caption";
  var current = 0, currentView = 0;
  var mapCard = section(left, "Trajectory (poses of the recorded decisions)");
  var svgNS = "http://www.w3.org/2000/svg";
  var svg = document.createElementNS(svgNS, "svg");
  svg.setAttribute("class", "traj");
  mapCard.appendChild(svg);

  var toolCard = section(right, "Tool call and feedback", "tool-card");
  var planCard = section(right, "Planner", "planner-card");
  var valCard = section(right, "Validation", "validation-card");
  var todoCard = section(right, "Subgoal and TODO memory", "todo-card");
  var graphCard = section(right, "ST graph, retrieval, executor", "graph-card");
  var stopCard = section(right, "Stop checks", "stop-card");
  var eventsCard = section(right, "Events", "events-card");
  var rawCard = section(right, "Raw event", "raw-card");

  function clear(node) {
    while (node.childNodes.length > 1) node.removeChild(node.lastChild);
  }
  function pre(parent, text, id) {
    var p = add(parent, el("pre", null, text));
    if (id) p.id = id;
    return p;
  }

  // A run over several floors keeps one map per floor: "follow" shows the floor of the
  // decision on the slider, a floor's button pins that one; poses are drawn on their floor.
  var floorMaps = (data.map && data.map.floors) || [];
  var floorChoice = "follow";
  var floorButtons = [];
  var floorShown = null;
  if (floorMaps.length) {
    var floorBar = add(mapCard, el("div", "floors"));
    floorBar.id = "floors";
    ["follow"].concat(floorMaps.map(function (f) { return f.number; })).forEach(function (n) {
      var b = add(floorBar, el("button", null, n === "follow" ? "follow" : "floor " + n));
      b.setAttribute("data-floor", String(n));
      b.addEventListener("click", function () { floorChoice = n; drawTrajectory(current); });
      floorButtons.push(b);
    });
    floorShown = add(floorBar, el("span", "label"));
    floorShown.id = "floor-shown";
  }

  function drawTrajectory(upTo) {
    while (svg.firstChild) svg.removeChild(svg.firstChild);
    var m = data.map, shown = null;
    if (floorMaps.length) {
      var here = steps[upTo] && steps[upTo].event.floor;
      shown = floorChoice !== "follow" ? floorChoice : (here != null ? here : data.map.floor);
      m = floorMaps.filter(function (f) { return f.number === shown; })[0] || null;
      floorButtons.forEach(function (b) {
        b.className = b.getAttribute("data-floor") === String(floorChoice) ? "on" : "";
      });
      floorShown.textContent = "floor " + shown + (m ? " (z " + m.z_m.toFixed(2) + " m)" : " (no map)");
    }
    var onShown = function (s) { return shown === null || s.event.floor === shown; };
    var pts = [];
    steps.forEach(function (s, i) {
      var p = s.event.pose;
      if (p && isFinite(p.x_m) && isFinite(p.y_m) && onShown(s)) pts.push({ p: p, i: i });
    });
    var goals = [];
    ((data.metrics && data.metrics.goals) || []).forEach(function (g) {
      var p = Array.isArray(g) ? g : (g && (g.at || g.position));
      if (Array.isArray(p) && isFinite(p[0]) && isFinite(p[1])) goals.push(p);
    });
    var mapSrc = m && images[m.key];
    if (!pts.length && !mapSrc) return;
    var xs = pts.map(function (q) { return q.p.x_m; }).concat(goals.map(function (g) { return g[0]; }));
    var ys = pts.map(function (q) { return q.p.y_m; }).concat(goals.map(function (g) { return g[1]; }));
    // The agent's recorded occupancy map under the poses (explored free space, obstacles).
    if (mapSrc) {
      var im = document.createElementNS(svgNS, "image");
      im.setAttribute("href", mapSrc);
      im.setAttribute("x", m.x_m); im.setAttribute("y", -(m.y_m + m.height_m));
      im.setAttribute("width", m.width_m); im.setAttribute("height", m.height_m);
      im.setAttribute("preserveAspectRatio", "none");
      im.setAttribute("class", "map");
      svg.appendChild(im);
      xs.push(m.x_m, m.x_m + m.width_m);
      ys.push(m.y_m, m.y_m + m.height_m);
    }
    var minx = Math.min.apply(null, xs) - 1, maxx = Math.max.apply(null, xs) + 1;
    var miny = Math.min.apply(null, ys) - 1, maxy = Math.max.apply(null, ys) + 1;
    svg.setAttribute("viewBox", minx + " " + (-maxy) + " " + (maxx - minx) + " " + (maxy - miny));
    function line(a, b, cls) {
      var l = document.createElementNS(svgNS, "line");
      l.setAttribute("x1", a.x_m); l.setAttribute("y1", -a.y_m);
      l.setAttribute("x2", b.x_m); l.setAttribute("y2", -b.y_m);
      l.setAttribute("class", cls);
      svg.appendChild(l);
    }
    function dot(x, y, r, cls) {
      var c = document.createElementNS(svgNS, "circle");
      c.setAttribute("cx", x); c.setAttribute("cy", -y); c.setAttribute("r", r);
      c.setAttribute("class", cls);
      svg.appendChild(c);
    }
    goals.forEach(function (g) { dot(g[0], g[1], 0.25, "goal"); });
    for (var i = 1; i < pts.length; i++) line(pts[i - 1].p, pts[i].p, pts[i].i <= upTo ? "done" : "todo");
    var cur = steps[upTo] && onShown(steps[upTo]) && steps[upTo].event.pose;
    if (cur && isFinite(cur.x_m)) {
      dot(cur.x_m, cur.y_m, 0.18, "agent");
      var yaw = cur.yaw_rad || 0;
      line(cur, { x_m: cur.x_m + 0.5 * Math.cos(yaw), y_m: cur.y_m + 0.5 * Math.sin(yaw) }, "heading");
    }
  }

  // One of the decision's views, with the boxes found on that frame up to this decision.
  function showView(k) {
    var s = steps[current] || {}, ev = s.event || {}, views = s.views || [];
    currentView = views.length ? (k + views.length) % views.length : 0;
    var v = views[currentView] || { id: null, key: s.frame_key, boxes: [] };
    var frame = v.key && images[v.key];
    if (frame) { frameImg.src = frame; frameWrap.style.display = ""; }
    else { frameImg.removeAttribute("src"); frameWrap.style.display = "none"; }
    while (boxLayer.firstChild) boxLayer.removeChild(boxLayer.firstChild);
    (v.boxes || []).forEach(function (b) {
      var f = b.frac || [0, 0, 0, 0];
      var d = add(boxLayer, el("div", "box " + b.kind + (b.step === current ? " now" : "")));
      d.style.left = (100 * Math.min(f[0], f[2])) + "%";
      d.style.top = (100 * Math.min(f[1], f[3])) + "%";
      d.style.width = (100 * Math.abs(f[2] - f[0])) + "%";
      d.style.height = (100 * Math.abs(f[3] - f[1])) + "%";
      var stepOf = steps[b.step] && steps[b.step].event;
      var when = stepOf && stepOf.decision !== undefined ? stepOf.decision : b.step;
      add(d, el("span", null, b.label + (b.step === current ? "" : " (decision " + when + ")")));
    });
    while (thumbs.firstChild) thumbs.removeChild(thumbs.firstChild);
    views.forEach(function (w, j) {
      var t = add(thumbs, el("img", "thumb" + (j === currentView ? " on" : "") + ((w.boxes || []).length ? " has-box" : "")));
      if (w.key && images[w.key]) t.src = images[w.key];
      t.alt = w.id || "view";
      t.title = w.id || "";
      t.addEventListener("click", function () { showView(j); });
    });
    var several = views.length > 1;
    prevView.disabled = nextView.disabled = !several;
    viewLabel.textContent = views.length ? "view " + (currentView + 1) + " of " + views.length + "  \u00b7  " + (v.id || "?") : "no frame";
    frameCaption.textContent = (v.id || ev.frame || "no frame") +
      ((v.boxes || []).length ? "  \u00b7  boxes: " + v.boxes.map(function (b) { return b.label; }).join(", ") : "") +
      (ev.goal_distance_m !== undefined ? "  \u00b7  goal distance " + fmt(ev.goal_distance_m) + " m (evaluator diagnostic)" : "");
  }
  prevView.addEventListener("click", function () { showView(currentView - 1); });
  nextView.addEventListener("click", function () { showView(currentView + 1); });

  function show(i) {
    if (!steps.length) { decisionNum.textContent = "-"; stepNum.textContent = "-"; return; }
    i = Math.max(0, Math.min(steps.length - 1, i | 0));
    slider.value = String(i);
    var s = steps[i], ev = s.event || {};
    decisionNum.textContent = fmt(ev.decision !== undefined ? ev.decision : i);
    stepNum.textContent = fmt(ev.step);
    position.textContent = "  (" + (i + 1) + " of " + steps.length + ")";
    terminal.textContent = ev.terminal ? "  \u00b7  terminal" : "";
    try { history.replaceState(null, "", "#step=" + i); } catch (e) { /* file: URLs may refuse */ }

    var dash = s.dashboard_key && images[s.dashboard_key];
    dashCard.style.display = dash ? "" : "none";
    if (dash) dashImg.src = dash; else dashImg.removeAttribute("src");
    current = i;
    showView(s.view || 0);
    drawTrajectory(i);

    clear(toolCard);
    add(toolCard, el("div", "tool", fmt(ev.tool)));
    pre(toolCard, pretty(ev.args), "tool-args");
    var fb = ev.feedback || {};
    var st = add(toolCard, el("div", "status " + (fb.status || ""), "feedback: " + fmt(fb.status)));
    st.id = "feedback-status";
    pre(toolCard, pretty(fb), "feedback");

    clear(planCard);
    var pl = ev.planner || {};
    add(planCard, kvTable(pl, ["kind", "role", "latency_ms"]));
    if (pl.images) add(planCard, el("div", "caption", "images: " + fmt(pl.images)));
    add(planCard, el("h3", null, "prompt"));
    pre(planCard, pretty(pl.prompt), "planner-prompt");
    add(planCard, el("h3", null, "reply"));
    pre(planCard, pretty(pl.reply), "planner-reply");
    add(planCard, el("h3", null, "proposal"));
    pre(planCard, pretty(ev.proposal), "proposal");

    clear(valCard);
    var v = ev.validation || {};
    add(valCard, el("div", "status " + (v.accepted ? "ok" : "rejected"),
      (v.accepted ? "accepted" : "rejected") + " (" + fmt(v.reason) + ")"));
    if (v.detail) add(valCard, el("div", null, v.detail));

    clear(todoCard);
    var sg = ev.subgoal;
    add(todoCard, el("div", "subgoal", "active subgoal: " + (sg ? (sg.todo_id + " " + sg.text) : "none")));
    var t = add(todoCard, el("table", "todos"));
    var hr = add(t, el("tr"));
    ["id", "status", "text", "result", "evidence"].forEach(function (h) { add(hr, el("th", null, h)); });
    (ev.todos || []).forEach(function (td) {
      var tr = add(t, el("tr"));
      add(tr, el("td", null, td.todo_id));
      add(tr, el("td", "st " + String(td.status || "").toLowerCase(), td.status));
      add(tr, el("td", null, td.text));
      add(tr, el("td", null, fmt(td.result)));
      add(tr, el("td", null, (td.evidence_ids || []).join(", ")));
    });

    clear(graphCard);
    add(graphCard, kvTable(ev.graph || {}));
    var r = ev.retrieval || {};
    add(graphCard, el("div", "caption", "retrieved places: " + fmt(r.place_ids)));
    if (r.text) pre(graphCard, r.text);
    add(graphCard, kvTable(Object.assign({}, ev.executor || {}, ev.map || {})));

    clear(stopCard);
    if (ev.stop_checks) add(stopCard, kvTable(ev.stop_checks));
    else add(stopCard, el("div", "caption", "no stop request this decision"));

    clear(eventsCard);
    var ul = add(eventsCard, el("ul", "events"));
    (ev.events || []).forEach(function (e) {
      add(ul, el("li", null, fmt(e.event_id) + "  " + fmt(e.kind) + "  " + fmt(e.detail)));
    });
    if (!(ev.events || []).length) add(eventsCard, el("div", "caption", "none"));

    clear(rawCard);
    var det = add(rawCard, el("details"));
    add(det, el("summary", null, "event JSON"));
    pre(det, JSON.stringify(ev, null, 2));
  }

  slider.addEventListener("input", function () { show(+slider.value); });
  prev.addEventListener("click", function () { show(+slider.value - 1); });
  next.addEventListener("click", function () { show(+slider.value + 1); });
  document.addEventListener("keydown", function (e) {
    if (e.target && (e.target.tagName === "TEXTAREA" || (e.target.tagName === "INPUT" && e.target !== slider))) return;
    if (e.key === "ArrowRight") { show(+slider.value + 1); e.preventDefault(); }
    if (e.key === "ArrowLeft") { show(+slider.value - 1); e.preventDefault(); }
    if (e.key === "ArrowDown") { showView(currentView + 1); e.preventDefault(); }
    if (e.key === "ArrowUp") { showView(currentView - 1); e.preventDefault(); }
  });
  function fromHash() {
    var m = /step=(\d+)/.exec(location.hash || "");
    return m ? +m[1] : null;
  }
  window.addEventListener("hashchange", function () {
    var i = fromHash();
    if (i !== null && i !== +slider.value) show(i);
  });
  var initial = fromHash();
  show(initial === null ? 0 : initial);
  window.__viewerReady = true;
})();
