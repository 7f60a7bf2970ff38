// viewer.js: draws the newest state of a run (served by viewer.py) on an SVG
// map in arena coordinates [mm], y up, to scale. One /state request is in
// flight at a time and each answer replaces the last, so a fast run drops
// frames here instead of queueing them.
"use strict";

const SVG = "http://www.w3.org/2000/svg";
const PATH_POINTS = 20000;      // true positions kept per robot (the server's trail keeps one each 5 mm)
const TAG_LIT_US = 1000000;     // a read tag stays lit for 1 s of simulated time
const KIND = { 0: "idle", 1: "straight", 2: "rotate", 3: "stop", 4: "grid" };
const ROLE = { 0: "", 1: "leader", 2: "follower", 3: "target" };   // radio_msg_t.ROLE_*

let world = null;
const L_LABEL = 110;            // label offset from the robot's centre [mm]
const robots = {};              // id -> {g, est, path, points}
const tagEls = {};              // tag id -> circle
const litUntil = {};            // tag id -> utime [us]

function el(name, attrs, parent) {
  const e = document.createElementNS(SVG, name);
  for (const k in attrs) e.setAttribute(k, attrs[k]);
  if (parent) parent.appendChild(e);
  return e;
}

function rid(id) { return "R" + String(id).padStart(2, "0"); }

function message(text) { document.getElementById("message").textContent = text || ""; }

function drawWorld(w) {
  const a = w.arena, m = Math.max(50, Math.max(a.x_max_mm - a.x_min_mm, a.y_max_mm - a.y_min_mm) / 60 * 4);
  const map = document.getElementById("map");
  map.setAttribute("viewBox", [a.x_min_mm - m, a.y_min_mm - m,
    a.x_max_mm - a.x_min_mm + 2 * m, a.y_max_mm - a.y_min_mm + 2 * m].join(" "));
  // world frame: y up (SVG's y grows downwards)
  document.getElementById("world").setAttribute("transform",
    "translate(0," + (a.y_max_mm + a.y_min_mm) + ") scale(1,-1)");
  document.getElementById("title").textContent = "run: " + w.name;
  const walls = document.getElementById("walls");
  el("rect", { x: a.x_min_mm, y: a.y_min_mm, width: a.x_max_mm - a.x_min_mm,
    height: a.y_max_mm - a.y_min_mm, fill: "none", stroke: w.arena.walls ? "#555" : "#bbb",
    "stroke-width": w.arena.walls ? 12 : 2 }, walls);
  drawAxes(a);
  if (w.grid) {
    const g = w.grid, grid = document.getElementById("grid");
    for (let c = 0; c < g.cols; c++)
      for (let r = 0; r < g.rows; r++)
        el("rect", { class: "cell", x: g.origin_x_mm + c * g.cell_mm, y: g.origin_y_mm + r * g.cell_mm,
          width: g.cell_mm, height: g.cell_mm, "stroke-width": 2 }, grid);
  }
  const obs = document.getElementById("obstacles");
  for (const o of w.obstacles || []) {
    if (o.kind === "cylinder") {
      el("circle", { class: "obstacle", cx: o.x_mm, cy: o.y_mm, r: o.radius_mm }, obs);
    } else {   // box or wall segment: a rectangle along theta
      const g = el("g", {}, obs);
      el("rect", { class: "obstacle", x: -o.length_mm / 2, y: -o.width_mm / 2, width: o.length_mm,
        height: o.width_mm }, g);
      place(g, o.x_mm, o.y_mm, o.theta_rad);
    }
  }
  const tags = document.getElementById("tags");
  for (const t of w.rfid.tags)
    tagEls[t.id] = el("circle", { class: "tag", cx: t.x_mm, cy: t.y_mm,
      r: Math.max(w.rfid.radius_mm, 8), id: "tag-" + t.id }, tags);
  const L = w.robot_model.chassis_length_mm, W = w.robot_model.chassis_width_mm;
  for (const r of w.robots) {
    const g = el("g", { class: "robot", id: "robot-" + rid(r.id) }, document.getElementById("robots"));
    el("rect", { class: "body", x: -L / 2, y: -W / 2, width: L, height: W, "stroke-width": 3 }, g);
    el("line", { class: "nose", x1: 0, y1: 0, x2: L / 2 + 20, y2: 0, "stroke-width": 6 }, g);
    const est = el("rect", { class: "estimate", x: -L / 2, y: -W / 2, width: L, height: W,
      "stroke-width": 3, id: "estimate-" + rid(r.id), visibility: "hidden" }, document.getElementById("robots"));
    const path = el("polyline", { class: "path", "stroke-width": 4, points: "" }, document.getElementById("paths"));
    // the id beside the robot, upright (the world group flips y)
    const label = el("text", { class: "label", "font-size": 90 }, document.getElementById("labels"));
    label.textContent = rid(r.id);
    robots[r.id] = { g, est, path, label, points: [], tasks: r.tasks };
  }
  buildTable(w);
}

// A "nice" step (1, 2 or 5 x 10^k mm) that gives about n ticks over span.
function niceStep(span, n) {
  const raw = span / n, p = Math.pow(10, Math.floor(Math.log10(raw)));
  return [1, 2, 5, 10].map(k => k * p).find(k => k >= raw);
}

// mm axes along the arena's bottom and left edges, and a scale bar in the bottom-left corner.
function drawAxes(a) {
  const g = document.getElementById("axes");
  const w = a.x_max_mm - a.x_min_mm, h = a.y_max_mm - a.y_min_mm, fs = Math.max(w, h) / 60;
  const step = niceStep(Math.max(w, h), 8), tick = fs * 0.6;
  const label = (text, x, y, anchor) => {   // upright text (the world group flips y)
    const t = el("text", { class: "axis-label", "font-size": fs, "text-anchor": anchor,
      transform: "translate(" + x + "," + y + ") scale(1,-1)" }, g);
    t.textContent = text;
  };
  for (let x = Math.ceil(a.x_min_mm / step) * step; x <= a.x_max_mm; x += step) {
    el("line", { class: "axis", x1: x, y1: a.y_min_mm, x2: x, y2: a.y_min_mm - tick, "stroke-width": fs / 8 }, g);
    label(String(x), x, a.y_min_mm - tick - fs, "middle");
  }
  for (let y = Math.ceil(a.y_min_mm / step) * step; y <= a.y_max_mm; y += step) {
    el("line", { class: "axis", x1: a.x_min_mm, y1: y, x2: a.x_min_mm - tick, y2: y, "stroke-width": fs / 8 }, g);
    label(String(y), a.x_min_mm - tick - fs * 0.2, y - fs * 0.35, "end");
  }
  label("x [mm]", a.x_max_mm, a.y_min_mm - tick - 2.2 * fs, "end");
  label("y [mm]", a.x_min_mm - tick - fs * 0.2, a.y_max_mm + fs * 0.5, "end");
  // the scale bar: a round length near a fifth of the arena's width, inside its bottom-left corner
  const bar = niceStep(w, 5), x0 = a.x_min_mm + fs, y0 = a.y_min_mm + 1.5 * fs;
  const sb = el("g", { id: "scale-bar", "data-length-mm": bar }, g);
  el("line", { class: "scale", x1: x0, y1: y0, x2: x0 + bar, y2: y0, "stroke-width": fs / 3 }, sb);
  for (const x of [x0, x0 + bar])
    el("line", { class: "scale", x1: x, y1: y0 - fs / 2, x2: x, y2: y0 + fs / 2, "stroke-width": fs / 6 }, sb);
  const t = el("text", { class: "axis-label", "font-size": fs, "text-anchor": "middle",
    transform: "translate(" + (x0 + bar / 2) + "," + (y0 + fs * 0.4) + ") scale(1,-1)" }, sb);
  t.textContent = bar >= 1000 ? (bar / 1000) + " m" : bar + " mm";
}

// The paths from the start of the run (live) or of the log (replay), as the server keeps them: a replay
// draws the part up to the shown time, a live page continues from them with the ticks it draws.
let trail = null;
function loadTrail() {
  fetch("/trail").then(r => r.json()).then(t => { trail = t; }).catch(() => {});
}

function trailUpTo(points, utime) {
  let lo = 0, hi = points.length;   // the first point after utime
  while (lo < hi) { const mid = (lo + hi) >> 1; if (points[mid][0] <= utime) lo = mid + 1; else hi = mid; }
  return points.slice(0, lo).map(p => [p[1], p[2]]);
}

function buildTable(w) {
  const body = document.querySelector("#robots-table tbody");
  for (const r of w.robots) {
    const tr = document.createElement("tr");
    tr.id = "row-" + rid(r.id);
    tr.innerHTML = "<td>" + rid(r.id) + "</td><td class='tasks'></td><td class='err'></td>" +
      "<td class='tags'></td><td class='role'></td><td class='slot'></td><td class='state'></td>";
    body.appendChild(tr);
    const opt = document.createElement("option");
    opt.value = r.id;
    opt.textContent = rid(r.id);
    document.getElementById("task-robot").appendChild(opt);
  }
  if (w.formation) {
    document.getElementById("formation-box").hidden = false;
    for (const name in w.formation.shapes) {
      const opt = document.createElement("option");
      opt.value = opt.textContent = name;
      document.getElementById("shape").appendChild(opt);
    }
    document.getElementById("task-robot").value = w.formation.target;   // "move the target"
  }
}

const SHAPE_NAME = { 1: "line", 2: "column", 3: "wedge", 4: "diamond", 5: "custom" };

// The formation command in force drawn around the TRUE target pose: each
// slot's place (eq 9 of paper 000: the offset turned by the target's
// heading) and each follower's distance to it [mm], for the table.
function drawSlots(f, t) {
  const g = document.getElementById("slots");
  g.replaceChildren();
  const err = {};
  if (!f) return err;
  const target = t.robots.find(r => r.id === f.target_id);
  if (!target) return err;
  document.getElementById("formation-now").textContent =
    (SHAPE_NAME[f.formation] || "?") + " (command " + f.seq + ")";
  el("circle", { class: "target-ring", cx: target.x_mm, cy: target.y_mm, r: 140, "stroke-width": 4 }, g);
  const c = Math.cos(target.theta_rad), s = Math.sin(target.theta_rad);
  for (const slot of f.slots) {
    if (!slot.robot_id) continue;
    const x = target.x_mm + c * slot.forward_mm - s * slot.left_mm;
    const y = target.y_mm + s * slot.forward_mm + c * slot.left_mm;
    el("circle", { class: "slot", cx: x, cy: y, r: 40, "stroke-width": 5, id: "slot-" + rid(slot.robot_id) }, g);
    const r = t.robots.find(q => q.id === slot.robot_id);
    if (r) err[slot.robot_id] = Math.hypot(r.x_mm - x, r.y_mm - y);
  }
  return err;
}

function place(e, x, y, th) {
  e.setAttribute("transform", "translate(" + x + "," + y + ") rotate(" + (th * 180 / Math.PI) + ")");
}

function draw(s) {
  const t = s.tick;
  if (!t) return;
  document.body.dataset.tick = t.tick;
  document.body.dataset.frames = Number(document.body.dataset.frames || 0) + 1;   // drawn frames (benchmark)
  document.body.dataset.utime = t.utime;
  const rtf = s.realtime_factor == null ? "" : ", " + s.realtime_factor.toFixed(1) + "x real time";
  document.getElementById("clock").textContent = "t = " + (t.utime / 1e6).toFixed(2) + " s, tick " +
    t.tick + rtf + (s.control && s.control.paused ? " (paused)" : "") +
    (s.bad_messages ? ", " + s.bad_messages + " bad messages" : "");
  const slotErr = drawSlots(s.formation, t);
  const v8 = s.validator;
  document.getElementById("validator").textContent = v8 ? "validator: " +
    (v8.contacts_recorded ? v8.robot_robot + " robot-robot, " + v8.robot_wall + " robot-wall, " +
      v8.robot_obstacle + " robot-obstacle contacts" : "contacts not recorded (kinematic)") +
    ", min separation " + (v8.min_separation_mm == null ? "-" : v8.min_separation_mm.toFixed(0) + " mm") +
    (v8.out_of_arena ? ", " + v8.out_of_arena + " out of the arena" : "") : "";
  for (const r of t.robots) {
    const v = robots[r.id];
    if (!v) continue;
    place(v.g, r.x_mm, r.y_mm, r.theta_rad);
    v.label.setAttribute("transform", "translate(" + (r.x_mm + L_LABEL) + "," + (r.y_mm + L_LABEL) + ") scale(1,-1)");
    v.g.dataset.xMm = r.x_mm;
    v.g.dataset.yMm = r.y_mm;
    v.g.dataset.tick = t.tick;
    const kept = trail && trail.robots[String(r.id)];
    if (kept && (s.mode === "replay" || !v.seeded)) {
      // replay: the log's path up to the time shown; live: seeded once with the path since the run began
      v.points = trailUpTo(kept, t.utime);
      v.seeded = true;
    } else if (v.lastTick != null && (t.tick < v.lastTick || t.tick > v.lastTick + 100)) {
      v.points = [];   // a seek (or a long gap): the old path would draw a false line
    }
    v.lastTick = t.tick;
    const last = v.points[v.points.length - 1];
    if (!last || Math.hypot(last[0] - r.x_mm, last[1] - r.y_mm) > 5 || s.mode === "replay") {
      v.points.push([r.x_mm, r.y_mm]);
      if (v.points.length > PATH_POINTS) v.points.shift();
      v.path.setAttribute("points", v.points.map(p => p[0].toFixed(1) + "," + p[1].toFixed(1)).join(" "));
    }
    if (r.rfid_tag_id) litUntil[r.rfid_tag_id] = t.utime + TAG_LIT_US;
    const st = s.status[String(r.id)];
    const row = document.getElementById("row-" + rid(r.id));
    row.querySelector(".slot").textContent = slotErr[r.id] == null ? "" : slotErr[r.id].toFixed(0) + " mm";
    const h = (s.heard || {})[String(r.id)];   // what its last broadcast said
    row.querySelector(".role").textContent = h ? (ROLE[h.role] || "?") + (h.slot >= 0 ? " slot " + h.slot : "") : "";
    if (st) {
      place(v.est, st.x_mm, st.y_mm, st.theta_rad);
      v.est.setAttribute("visibility", "visible");
      row.querySelector(".tasks").textContent = st.tasks_done + "/" + v.tasks;
      // estimate against the truth at the status's own time (the server pairs them)
      row.querySelector(".err").textContent = st.truth_xy_mm ?
        Math.hypot(st.x_mm - st.truth_xy_mm[0], st.y_mm - st.truth_xy_mm[1]).toFixed(1) : "";
      row.querySelector(".tags").textContent = st.tags_read;
      row.querySelector(".state").textContent = (KIND[st.active_kind] || "?") +
        (st.last_error ? " err " + st.last_error : "") + (st.rejected ? ", " + st.rejected + " refused" : "");
    }
  }
  for (const id in tagEls) tagEls[id].classList.toggle("lit", (litUntil[id] || 0) > t.utime);
  const radio = document.getElementById("radio");
  radio.replaceChildren();
  const pos = {};
  for (const r of t.robots) pos[r.id] = r;
  for (const d of t.radio || [])
    for (const to of d.to)
      if (pos[d.from] && pos[to])
        el("line", { class: "radio-link", x1: pos[d.from].x_mm, y1: pos[d.from].y_mm,
          x2: pos[to].x_mm, y2: pos[to].y_mm, "stroke-width": 4 }, radio);
  const cam = document.getElementById("camera");
  cam.replaceChildren();
  if (s.camera)
    for (const p of s.camera.poses) {
      el("line", { class: "detection", x1: p.x_mm - 25, y1: p.y_mm, x2: p.x_mm + 25, y2: p.y_mm, "stroke-width": 4 }, cam);
      el("line", { class: "detection", x1: p.x_mm, y1: p.y_mm - 25, x2: p.x_mm, y2: p.y_mm + 25, "stroke-width": 4 }, cam);
    }
  const objs = document.getElementById("objects");
  objs.replaceChildren();
  for (const o of t.objects || []) {
    const g = el("g", { id: "object-" + o.id }, objs);
    const size = (world.objects || [])[o.id - 1] || { length_mm: 120, width_mm: 120 };   // object_id counts from 1
    el("rect", { class: "object", x: -size.length_mm / 2, y: -size.width_mm / 2, width: size.length_mm,
      height: size.width_mm }, g);
    place(g, o.x_mm, o.y_mm, o.theta_rad);
  }
  if (s.timeline) {
    document.getElementById("timeline-box").hidden = false;
    const tl = s.timeline, span = tl.end_us - tl.start_us;
    const slider = document.getElementById("timeline");
    if (document.activeElement !== slider && span > 0)
      slider.value = Math.round(1000 * (tl.now_us - tl.start_us) / span);
    document.getElementById("timeline-label").textContent =
      ((tl.now_us - tl.start_us) / 1e6).toFixed(1) + " / " + (span / 1e6).toFixed(1) + " s";
  }
}

async function control(body) {
  // the run's token came with the page: the viewer takes controls only with it
  const token = document.querySelector('meta[name="ftb-token"]').content;
  const r = await fetch("/control", { method: "POST",
    headers: { "Content-Type": "application/json", "X-FTB-Token": token }, body: JSON.stringify(body) });
  const answer = await r.json();
  message(r.ok ? (answer.sent ? "sent on " + answer.sent : "") : answer.error);
  return r.ok;
}

const LIMIT = { straight: "straight_mm", rotate: "rotate_deg", stop: "stop_ms" };
let picking = false;
let lastState = null;

// The number in input id, or null with a message (nothing is sent).
function checkedNumber(id, lo, hi, what) {
  const text = document.getElementById(id).value.trim();
  const v = Number(text);
  if (text === "" || !Number.isFinite(v) || v < lo || v > hi) {
    message(what + " must be a number in [" + lo + ", " + hi + "], got '" + text + "'; nothing sent");
    return null;
  }
  return v;
}

// The selected robot turns toward the clicked point and drives to it, as
// two tasks planned from its own estimate (what the upper computer knows).
async function moveTo(e) {
  picking = false;
  document.getElementById("map").classList.remove("picking");
  const p = document.getElementById("map").createSVGPoint();
  p.x = e.clientX; p.y = e.clientY;
  const q = p.matrixTransform(document.getElementById("world").getScreenCTM().inverse());
  const id = Number(document.getElementById("task-robot").value);
  const st = lastState && lastState.status[String(id)];
  if (!st) return message(rid(id) + " has not reported its pose yet; nothing sent");
  const dx = q.x - st.x_mm, dy = q.y - st.y_mm;
  let turn = Math.atan2(dy, dx) - st.theta_rad;
  turn = Math.atan2(Math.sin(turn), Math.cos(turn)) * 180 / Math.PI;
  if (await control({ action: "task", robot: id, kind: "rotate", value: turn, speed_mm_s: 0 }))
    await control({ action: "task", robot: id, kind: "straight", value: Math.hypot(dx, dy), speed_mm_s: 0 });
}

function wire() {
  document.getElementById("pause").onclick = () => control({ action: "pause" });
  document.getElementById("resume").onclick = () => control({ action: "resume" });
  document.getElementById("set-speed").onclick = () => {
    const text = document.getElementById("speed").value.trim();
    const v = Number(text);
    // checked here first, and again by the server before anything is sent
    if (text === "" || !Number.isFinite(v) || v < 0.01 || v > 1000)
      return message("speed must be a number in [0.01, 1000], got '" + text + "'; nothing sent");
    control({ action: "speed", speed: v });
  };
  document.getElementById("switch").onclick = () =>
    control({ action: "formation", shape: document.getElementById("shape").value });
  document.getElementById("send-task").onclick = () => {
    const kind = document.getElementById("task-kind").value;
    const value = checkedNumber("task-value", kind === "stop" ? 0 : -world.task_limits[LIMIT[kind]],
      world.task_limits[LIMIT[kind]], kind);
    const speed = checkedNumber("task-speed", 0, world.task_limits.speed_mm_s, "speed");
    if (value == null || speed == null) return;
    control({ action: "task", robot: Number(document.getElementById("task-robot").value), kind: kind,
      value: value, speed_mm_s: speed });
  };
  document.getElementById("move-target").onclick = () => {
    picking = !picking;
    document.getElementById("map").classList.toggle("picking", picking);
    message(picking ? "click the map where the robot should go" : "");
  };
  document.getElementById("map").onclick = e => { if (picking) moveTo(e); };
  document.getElementById("timeline").onchange = e => {
    fetch("/state").then(r => r.json()).then(s => {
      const tl = s.timeline;
      control({ action: "seek", t_s: (tl.end_us - tl.start_us) / 1e6 * e.target.value / 1000 });
    });
  };
}

async function poll() {
  try {
    const r = await fetch("/state", { cache: "no-store" });
    lastState = await r.json();
    draw(lastState);
  } catch (e) {
    message("viewer server not answering: " + e);
  }
  setTimeout(poll, 33);
}

fetch("/world").then(r => r.json()).then(w => { world = w; drawWorld(w); wire(); loadTrail(); poll(); });
