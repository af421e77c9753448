// The rpnn planning page: a map, a start and a goal, one or two planners side by side,
// for a point robot or a car (poses: press at the position, drag towards the heading).
// Plain JavaScript against the JSON API of rpnn serve (documented at /api).
"use strict";

const COLORS = {
  free: [255, 255, 255], obstacle: [20, 20, 20], heat: [255, 140, 0],
  tree: "rgba(70, 110, 200, 0.55)", path: "#e6007e", optimal: "#1a9e3a",
  start: "#e02020", goal: "#1f3fe0", footprint: "#e07000",
};
const DISPLAY_PX = 448;  // canvas side on the page (CSS pixels)

// The first view: a generated problem where the predicted region visibly helps, with both
// planners already run on the page's default settings (seed 0, 5 000 samples, 1.03 c*). On
// this city map RRT* ends above 1.03 c* (for every seed 0-9) while RPNN-RRT* meets it in a
// fraction of the samples; tests/test_serve_browser.py checks it against the library.
const EXAMPLE = { family: "city", width: 128, height: 128, seed: 5,
                  planners: ["rrt-star", "rpnn-rrt-star"] };
// The "Car example" button: a parking lot, a forward-only car of the footprint and radius
// the car model (rpnn-car) was trained for, start and goal poses from the generate endpoint
// (the goal a free bay), and the learned region's car RRT* beside the corridor's (the
// default car planner), run with run seed 0 and this budget: the predicted region, both
// trees and both paths; tests/test_serve_car.py checks that both solve it.
const CAR_EXAMPLE = { family: "parking", width: 128, height: 128, seed: 0, budget: 5000,
                      robot: { kind: "car", turning_radius: 3.5, reverse: false,
                               footprint: { kind: "rectangle", length: 2.5, width: 1.25, offset: 0.75 } },
                      planners: ["car-rpnn-rrt-star", "car-corridor-rrt-star"] };
const DRAG_CELLS = 0.75;  // a press that moves less than this is a click (keeps the heading)

const state = {
  width: 0, height: 0, occ: null,  // occ: Uint8Array (H * W), 1 = obstacle, row-major
  start: null, goal: null,         // [x, y] in cell units
  theta: { start: 0, goal: 0 },    // a car's headings (radians from +x towards +y)
  placing: null,                   // a pose being placed: { which, at: [x, y], dragged }
  cStar: null, optimal: null,      // from /api/oracle
  results: [null, null],           // /api/plan answers per view
  heat: [null, null],              // Float32Array (H * W) of region probabilities
  planners: [],
  painting: false,
  epoch: 0,                        // bumped when the problem changes: older answers are dropped
  mapTicket: 0,                    // bumped by each map request and edit: older maps are dropped
};
window.rpnnState = state;  // for the browser test and the curious
window.rpnnExample = EXAMPLE;
window.rpnnCarExample = CAR_EXAMPLE;

const $ = (id) => document.getElementById(id);

// ------------------------------------------------------------------ API and messages

async function api(path, body, asBlob = false) {
  const init = body instanceof FormData ? { method: "POST", body }
    : body !== undefined ? { method: "POST", headers: { "content-type": "application/json" },
                             body: JSON.stringify(body) } : {};
  const res = await fetch(path, init);
  if (!res.ok) {
    let detail = `${res.status} ${res.statusText}`;
    try { detail = (await res.json()).detail || detail; } catch (e) { /* not JSON */ }
    throw new Error(detail);
  }
  return asBlob ? res.blob() : res.json();
}

function showError(err) { $("error").textContent = String(err.message || err); $("error").hidden = false; }
function clearError() { $("error").hidden = true; $("error").textContent = ""; }
function status(text) { $("status").textContent = text; }

async function guarded(what, fn) {
  clearError();
  status(what + "…");
  try { await fn(); status(""); } catch (err) { status(""); showError(err); }
}

// -------------------------------------------------------------------- map encoding

function toBase64(bytes) {
  let text = "";
  for (let i = 0; i < bytes.length; i += 0x8000) {
    text += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
  }
  return btoa(text);
}

function fromBase64(text) {
  const raw = atob(text);
  const out = new Uint8Array(raw.length);
  for (let i = 0; i < raw.length; i++) out[i] = raw.charCodeAt(i);
  return out;
}

// numpy.packbits order: the first cell is the most significant bit of the first byte.
function packMap() {
  const out = new Uint8Array((state.occ.length + 7) >> 3);
  state.occ.forEach((v, i) => { if (v) out[i >> 3] |= 0x80 >> (i & 7); });
  return { height: state.height, width: state.width, bits: toBase64(out) };
}

function unpackBits(m) {
  const bytes = fromBase64(m.bits);
  const occ = new Uint8Array(m.height * m.width);
  for (let i = 0; i < occ.length; i++) occ[i] = (bytes[i >> 3] >> (7 - (i & 7))) & 1;
  return occ;
}

function isCar() { return document.querySelector("input[name=robot]:checked").value === "car"; }

// The robot of the form, as the API takes it (robot: {kind: "car", ...}).
function robotJSON() {
  if (!isCar()) return { kind: "point" };
  const fp = $("fp-kind").value === "disc"
    ? { kind: "disc", radius: floatValue("fp-radius"), offset: floatValue("fp-offset") }
    : { kind: "rectangle", length: floatValue("fp-length"), width: floatValue("fp-width"),
        offset: floatValue("fp-offset") };
  return { kind: "car", turning_radius: floatValue("car-radius"), reverse: $("car-reverse").checked,
           footprint: fp };
}

function setRobot(robot) {
  const car = robot.kind === "car";
  document.querySelector(`input[name=robot][value=${car ? "car" : "point"}]`).checked = true;
  if (car) {
    $("car-radius").value = String(robot.turning_radius);
    $("car-reverse").checked = Boolean(robot.reverse);
    const fp = robot.footprint;
    $("fp-kind").value = fp.kind;
    $("fp-offset").value = String(fp.offset || 0);
    if (fp.kind === "disc") $("fp-radius").value = String(fp.radius !== undefined ? fp.radius : fp.length / 2);
    else { $("fp-length").value = String(fp.length); $("fp-width").value = String(fp.width); }
  }
  robotChanged();
}

// The point problem: the car's reference points without headings (the oracle, the PNG).
function pointProblemJSON() {
  if (!state.start || !state.goal) throw new Error("place a start and a goal on the map first (click it)");
  return { map: packMap(), start: state.start, goal: state.goal };
}

function problemJSON() {
  const problem = pointProblemJSON();
  if (!isCar()) return problem;
  return { ...problem, start: [...state.start, state.theta.start], goal: [...state.goal, state.theta.goal],
           robot: robotJSON() };
}

// ------------------------------------------------------------------------ the state

function clearResults() {
  state.epoch += 1;
  state.cStar = null; state.optimal = null;
  state.results = [null, null]; state.heat = [null, null];
  renderPanel();
}

// start and goal: [x, y], [x, y, theta] (a car's pose: its heading is kept) or null.
function setMap(m, start, goal) {
  state.width = m.width; state.height = m.height; state.occ = unpackBits(m);
  state.start = start && start.slice(0, 2); state.goal = goal && goal.slice(0, 2);
  if (start && start.length === 3) state.theta.start = start[2];
  if (goal && goal.length === 3) state.theta.goal = goal[2];
  $("intro").hidden = true;
  const scale = Math.max(1, Math.floor(DISPLAY_PX / Math.max(m.width, m.height)));
  for (const k of [0, 1]) {
    const c = $("canvas-" + k);
    c.width = m.width * scale; c.height = m.height * scale;
    c.style.width = Math.min(DISPLAY_PX, c.width) + "px";
  }
  clearResults();
  draw();
}

function blankMap() {
  state.mapTicket += 1;
  const w = intValue("map-width"), h = intValue("map-height");
  setMap({ width: w, height: h, bits: toBase64(new Uint8Array((w * h + 7) >> 3)) }, null, null);
}

function intValue(id) { return parseInt($(id).value, 10); }
function floatValue(id) { return parseFloat($(id).value); }
function tool() { return document.querySelector("input[name=tool]:checked").value; }

// ------------------------------------------------------------------------- drawing

function cellImage(fill) {
  const img = new ImageData(state.width, state.height);
  for (let i = 0; i < state.occ.length; i++) {
    const rgba = fill(i);
    img.data.set(rgba, 4 * i);
  }
  const c = document.createElement("canvas");
  c.width = state.width; c.height = state.height;
  c.getContext("2d").putImageData(img, 0, 0);
  return c;
}

function polyline(ctx, pts, color, width, dash) {
  if (!pts || pts.length < 2) return;
  ctx.save();
  ctx.strokeStyle = color; ctx.lineWidth = width; ctx.setLineDash(dash || []);
  ctx.lineJoin = "round"; ctx.lineCap = "round";
  ctx.beginPath();
  ctx.moveTo(pts[0][0], pts[0][1]);
  for (const p of pts.slice(1)) ctx.lineTo(p[0], p[1]);
  ctx.stroke();
  ctx.restore();
}

function marker(ctx, p, color, radius) {
  if (!p) return;
  ctx.fillStyle = color; ctx.strokeStyle = "white"; ctx.lineWidth = 1.5;
  ctx.beginPath(); ctx.arc(p[0], p[1], radius, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
}

// The footprint's outline at a pose, in cells (Footprint.polygon of rpnn.maps.poses): a
// rectangle from `back` behind to `front` ahead of the reference point, or a disc whose
// centre lies `offset` ahead.
function outline(ctx, fp, pose, s) {
  const [x, y, th] = pose, c = Math.cos(th), si = Math.sin(th);
  ctx.beginPath();
  if (fp.kind === "disc") {
    const r = fp.radius !== undefined ? fp.radius : fp.length / 2;
    ctx.arc((x + fp.offset * c) * s, (y + fp.offset * si) * s, r * s, 0, 2 * Math.PI);
  } else {
    const front = fp.offset + fp.length / 2, back = fp.length / 2 - fp.offset, hw = fp.width / 2;
    const corners = [[front, -hw], [front, hw], [-back, hw], [-back, -hw]];
    corners.forEach(([u, v], i) => {
      const px = (x + u * c - v * si) * s, py = (y + u * si + v * c) * s;
      if (i === 0) ctx.moveTo(px, py); else ctx.lineTo(px, py);
    });
    ctx.closePath();
  }
  ctx.stroke();
}

function arrow(ctx, p, th, length, color) {
  const tip = [p[0] + length * Math.cos(th), p[1] + length * Math.sin(th)];
  const head = Math.min(10, 0.4 * length);
  ctx.save();
  ctx.strokeStyle = color; ctx.fillStyle = color; ctx.lineWidth = 2.5; ctx.lineCap = "round";
  ctx.beginPath(); ctx.moveTo(p[0], p[1]); ctx.lineTo(tip[0], tip[1]); ctx.stroke();
  ctx.beginPath(); ctx.moveTo(tip[0], tip[1]);
  for (const side of [-1, 1]) {
    const a = th + Math.PI + side * 0.45;
    ctx.lineTo(tip[0] + head * Math.cos(a), tip[1] + head * Math.sin(a));
  }
  ctx.closePath(); ctx.fill();
  ctx.restore();
}

// A car's path: forward parts solid, reverse parts dashed; over it the footprint every
// `every` cells of arc length (and at the goal).
function carPath(ctx, cp, fp, s, showPath, showFootprints) {
  const every = Math.max(4, 2.2 * Math.max(fp.length, fp.width));
  if (showPath) {
    let run = [cp.poses[0]];
    for (let i = 1; i < cp.poses.length; i++) {
      run.push(cp.poses[i]);
      if (i === cp.poses.length - 1 || cp.direction[i + 1] !== cp.direction[i]) {
        polyline(ctx, run.map((q) => [q[0] * s, q[1] * s]), COLORS.path, 3, cp.direction[i] < 0 ? [6, 4] : []);
        run = [cp.poses[i]];
      }
    }
  }
  if (!showFootprints) return;
  ctx.save(); ctx.strokeStyle = COLORS.footprint; ctx.lineWidth = 1.5; ctx.lineJoin = "round";
  let last = -Infinity;
  cp.poses.forEach((q, i) => {
    if (cp.s[i] - last >= every || i === cp.poses.length - 1) { outline(ctx, fp, q, s); last = cp.s[i]; }
  });
  ctx.restore();
}

function draw() {
  if (!state.occ) return;
  const mapImg = cellImage((i) => state.occ[i] ? [...COLORS.obstacle, 255] : [...COLORS.free, 255]);
  for (const k of [0, 1]) drawView(k, mapImg);
}

function drawView(k, mapImg) {
  const canvas = $("canvas-" + k);
  const ctx = canvas.getContext("2d");
  const s = canvas.width / state.width;  // canvas pixels per cell
  ctx.imageSmoothingEnabled = false;
  ctx.drawImage(mapImg, 0, 0, canvas.width, canvas.height);
  const heat = state.heat[k];
  if (heat && $("show-heat").checked) {
    ctx.drawImage(cellImage((i) => [...COLORS.heat, Math.round(150 * heat[i])]), 0, 0,
                  canvas.width, canvas.height);
  }
  const toPx = (pts) => pts && pts.map((p) => [p[0] * s, p[1] * s]);
  const res = state.results[k];
  if (res && res.tree && $("show-tree").checked) {
    ctx.save();
    ctx.strokeStyle = COLORS.tree; ctx.lineWidth = 1;
    ctx.beginPath();
    for (const [a, b] of res.tree) { ctx.moveTo(a[0] * s, a[1] * s); ctx.lineTo(b[0] * s, b[1] * s); }
    ctx.stroke();
    ctx.restore();
  }
  if (state.optimal && $("show-optimal").checked) polyline(ctx, toPx(state.optimal), COLORS.optimal, 2, [6, 4]);
  const car = res && res.car_path;
  if (car) carPath(ctx, res.car_path, res.robot.footprint, s, $("show-path").checked, $("show-footprints").checked);
  else if (res && res.path.length && $("show-path").checked) polyline(ctx, toPx(res.path), COLORS.path, 3);
  let r = Math.max(6, 1.2 * s);
  if (isCar()) {
    r = Math.max(3.5, 0.5 * s);  // small enough to leave the footprint and heading visible
    const fp = robotJSON().footprint;
    const length = Math.max(3, 1.3 * (fp.length || 2 * fp.radius || 0)) * s;
    for (const which of ["start", "goal"]) {
      const p = state[which];
      if (!p) continue;
      const pose = [p[0], p[1], state.theta[which]];
      if ($("show-footprints").checked && Number.isFinite(fp.offset)) {
        ctx.save(); ctx.strokeStyle = COLORS[which]; ctx.lineWidth = 2; outline(ctx, fp, pose, s); ctx.restore();
      }
      arrow(ctx, toPx([p])[0], state.theta[which], Math.max(length, 18), COLORS[which]);
    }
  }
  marker(ctx, state.start && toPx([state.start])[0], COLORS.start, r);
  marker(ctx, state.goal && toPx([state.goal])[0], COLORS.goal, r);
}

// --------------------------------------------------------------- clicks and the brush

function cellPoint(ev, canvas) {
  const rect = canvas.getBoundingClientRect();
  const x = (ev.clientX - rect.left) / rect.width * state.width;
  const y = (ev.clientY - rect.top) / rect.height * state.height;
  return [Math.min(Math.max(x, 0), state.width), Math.min(Math.max(y, 0), state.height)];
}

function paint(p, value) {
  const r = Math.max(0, intValue("brush") || 0);
  const c0 = Math.floor(p[0]), r0 = Math.floor(p[1]);
  for (let dr = -r; dr <= r; dr++) {
    for (let dc = -r; dc <= r; dc++) {
      const rr = r0 + dr, cc = c0 + dc;
      if (dr * dr + dc * dc > r * r + r || rr < 0 || cc < 0 || rr >= state.height || cc >= state.width) continue;
      state.occ[rr * state.width + cc] = value;
    }
  }
}

function onPointer(ev) {
  if (!state.occ) return;
  const canvas = ev.currentTarget;
  const p = cellPoint(ev, canvas);
  const t = tool();
  if (ev.type === "pointerdown") { $("intro").hidden = true; state.mapTicket += 1; }  // an edit
  // Start and goal: the press places the position (a cell centre), a drag from it sets a
  // car's heading (a plain click keeps the one it had); the tool moves on when released.
  if (ev.type === "pointerdown" && (t === "start" || t === "goal")) {
    const snapped = [Math.floor(p[0]) + 0.5, Math.floor(p[1]) + 0.5];
    state[t] = snapped;
    state.placing = { which: t, at: snapped };
    canvas.setPointerCapture(ev.pointerId);
    clearResults(); draw();
    return;
  }
  if (state.placing) {
    const { which, at } = state.placing;
    const dx = p[0] - at[0], dy = p[1] - at[1];
    if (Math.hypot(dx, dy) >= DRAG_CELLS) { state.theta[which] = Math.atan2(dy, dx); draw(); }
    if (ev.type === "pointerup") {
      state.placing = null;
      if (which === "start") document.querySelector("input[name=tool][value=goal]").checked = true;
      clearResults(); draw();
    }
    return;
  }
  if (t !== "draw" && t !== "erase") return;
  if (ev.type === "pointerdown") { state.painting = true; canvas.setPointerCapture(ev.pointerId); }
  if (ev.type === "pointerup") { state.painting = false; return; }
  if (!state.painting) return;
  paint(p, t === "draw" ? 1 : 0);
  clearResults(); draw();
}

// ----------------------------------------------------------------------- the panel

const ms = (s) => (s === null || s === undefined ? "–" : (1000 * s).toFixed(1));

// What a run achieved, in the same words for every planner: whether its cost met the
// target (1 + epsilon) c*, is a path above it, or whether there is no path at all.
function verdict(res) {
  if (!res) return { text: "", kind: "" };
  if (res.cost === null) {
    const samples = `${res.samples} sample${res.samples === 1 ? "" : "s"}`;
    return { text: `no path within the budget (${samples})`, kind: "none" };
  }
  const cost = `cost ${res.cost.toFixed(2)}`;
  if ((res.c_star === null || res.c_star === undefined) && res.robot && res.robot.kind === "car") {
    return { text: `path found (${cost}, ${res.samples} samples; a car has no exact c*)`, kind: "met" };
  }
  if (res.c_star === null || res.c_star === undefined) {
    return { text: `path found (${cost}; no c* to compare with)`, kind: "above" };
  }
  const eps = res.epsilon !== undefined ? res.epsilon : res.target_cost / res.c_star - 1;
  const factor = Number((1 + eps).toFixed(3));
  const target = factor === 1 ? "c*" : `${factor} c*`;
  const ratio = `ratio ${(res.cost / res.c_star).toFixed(4)}`;
  return res.success
    ? { text: `met ${target} (${cost}, c* ${res.c_star.toFixed(2)}, ${ratio})`, kind: "met" }
    : { text: `path found, but above ${target} (${cost}, ${ratio})`, kind: "above" };
}
window.rpnnVerdict = verdict;  // for the browser test

// When a neural planner's region reached its sampler: 0 when planning waited for it
// (sync), the samples drawn before it otherwise (async), or never when the run ended first.
function arrival(res) {
  if (!res.guidance) return "–";
  if (res.region_arrival_samples === null || res.region_arrival_samples === undefined) {
    return "after the run (unused)";
  }
  return res.guidance === "async" ? String(res.region_arrival_samples) : "0 (waited)";
}

function renderPanel() {
  for (const k of [0, 1]) {
    const res = state.results[k];
    const v = verdict(res);
    $(`r-result-${k}`).className = v.kind;
    const cells = {
      result: v.text,
      cost: res ? (res.cost === null ? "no path" : res.cost.toFixed(2)) : "",
      ratio: res && res.cost_ratio !== null ? res.cost_ratio.toFixed(4) : "",
      samples: res ? String(res.samples) : "",
      vertices: res ? String(res.vertices) : "",
      inference: res ? ms(res.inference_time_s) : "",
      arrival: res ? arrival(res) : "",
      planning: res ? ms(res.time_s) : "",
      total: res ? ms(res.total_time_s === undefined ? res.time_s : res.total_time_s) : "",
    };
    for (const [key, text] of Object.entries(cells)) $(`r-${key}-${k}`).textContent = text;
    const given = res && plannerInfo(res.planner).needs_region ? " (optimal region)" : "";
    const name = res ? res.planner + given : (k === 0 ? "A" : "B");
    $("col-" + k).textContent = name; $("title-" + k).textContent = name;
  }
  const what = isCar() ? "the reference point's exact optimum, a lower bound of the car's cost"
    : "exact optimum";
  $("c-star").textContent = state.cStar ? `c* = ${state.cStar.toFixed(2)} (${what})` : "";
}

// ---------------------------------------------------------------------------- runs

function chosenPlanners() {
  const names = [$("planner-a").value, $("planner-b").value];
  $("view-1").hidden = !names[1];
  return names;
}

const plannerInfo = (name) => state.planners.find((p) => p.name === name) || {};

// The planner lists hold the planners of the robot's space (r2: a point, se2: a car),
// keeping the chosen ones where they are still offered.
function fillPlanners() {
  const space = isCar() ? "se2" : "r2";
  const names = state.planners.filter((p) => (p.space || "r2") === space).map((p) => p.name);
  const [a, b] = [$("planner-a").value, $("planner-b").value];
  fill($("planner-a"), names, false);
  fill($("planner-b"), names, true);
  const second = space === "se2" ? ["hybrid-a-star", "car-corridor-rrt-star"] : ["rpnn-rrt-star"];
  $("planner-a").value = names.includes(a) ? a : names[0] || "";
  const bDefault = second.find((n) => names.includes(n)) || "";
  $("planner-b").value = b === "" || names.includes(b) ? (b || bDefault) : bDefault;
  chosenPlanners();
}

function robotChanged() {
  const car = isCar();
  $("car-settings").hidden = !car;
  const disc = $("fp-kind").value === "disc";
  $("fp-rectangle").hidden = disc; $("fp-disc").hidden = !disc;
  if (state.planners.length) fillPlanners();
  clearResults(); draw();
}

// Runs the chosen planners; true when their answers are shown (false when the problem
// changed while they ran: those answers are dropped).
async function run() {
  const problem = problemJSON();
  const names = chosenPlanners();
  clearResults(); draw();
  const epoch = state.epoch;
  const car = Boolean(problem.robot);
  // A car has no exact optimum: the oracle's path of its reference point is shown as a
  // lower bound (when that point is free), and the car's runs spend their whole budget.
  let oracle = null;
  try { oracle = await api("/api/oracle", { problem: car ? pointProblemJSON() : problem }); } catch (err) {
    if (!car) throw err;
  }
  if (epoch !== state.epoch) return false;
  if (oracle) { state.cStar = oracle.cost; state.optimal = oracle.path; }
  const settings = {
    seed: intValue("seed"), bias: floatValue("bias"), max_samples: intValue("budget"),
    epsilon: floatValue("epsilon"), c_star: car ? null : oracle.cost, guidance: $("guidance").value,
  };
  // A region planner is given the exact region (the training label); a neural one predicts.
  // One request at a time, so that no run's timings include another's work (or the first
  // loading of a model).
  const results = [], predictions = [];
  for (const name of names) {
    const info = plannerInfo(name);
    results.push(name ? await api("/api/plan", {
      problem, planner: name, ...settings, region: info.needs_region ? "optimal" : "none",
    }) : null);
    predictions.push(name && info.neural ? await api("/api/predict", { problem, planner: name }) : null);
    if (epoch !== state.epoch) return false;
  }
  state.results = results;
  state.heat = predictions.map((p, k) => p
    ? Float32Array.from(fromBase64(p.probabilities.bytes), (v) => v / 255)
    : results[k] && results[k].region ? Float32Array.from(unpackBits(results[k].region)) : null);
  renderPanel(); draw();
  return true;
}

// ----------------------------------------------------------------------- downloads

function save(blob, name) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(blob); a.download = name;
  document.body.appendChild(a); a.click(); a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

const json = (obj) => new Blob([JSON.stringify(obj)], { type: "application/json" });

async function downloadResult() {
  if (!state.results.some(Boolean)) throw new Error("nothing to download yet: press Run first");
  save(json({ problem: problemJSON(), c_star: state.cStar, optimal_path: state.optimal,
              results: state.results.filter(Boolean) }), "result.json");
}

// ------------------------------------------------------------------------ start-up

async function upload() {
  const file = $("upload-map").files[0];
  if (!file) throw new Error("choose a .png or .map file to upload");
  const form = new FormData();
  form.append("map", file);
  const scen = $("upload-scen").files[0];
  if (scen) { form.append("scen", scen); form.append("index", String(intValue("upload-index"))); }
  const ticket = ++state.mapTicket;
  const res = await api("/api/maps/upload", form);
  if (ticket !== state.mapTicket) return false;  // another map came after it
  setMap(res.map, res.start, res.goal);
  return true;
}

// True when the map is shown (false when another map or an edit came after it).
async function generate() {
  const ticket = ++state.mapTicket;
  const body = {
    family: $("family").value, width: intValue("map-width"), height: intValue("map-height"),
    seed: intValue("map-seed"),
  };
  if (isCar()) body.robot = robotJSON();  // poses where this car fits
  const res = await api("/api/maps/generate", body);
  if (ticket !== state.mapTicket) return false;
  setMap(res.map, res.start, res.goal);
  return true;
}

function fill(select, names, withNone) {
  select.innerHTML = "";
  if (withNone) select.add(new Option("(none)", ""));
  for (const n of names) select.add(new Option(n, n));
}

async function init() {
  const [planners, families] = await Promise.all([api("/api/planners"), api("/api/families")]);
  state.planners = planners;
  fill($("family"), families, false);
  const names = planners.map((p) => p.name);
  fillPlanners();
  $("car-example").disabled = !families.includes(CAR_EXAMPLE.family) ||
    !CAR_EXAMPLE.planners.every((n) => names.includes(n));
  if (!families.includes(EXAMPLE.family) || !EXAMPLE.planners.every((n) => names.includes(n))) {
    chosenPlanners(); blankMap();
    return;
  }
  await showExample();
}

// The example problem, generated and run as if the user had pressed Generate and Run.
async function showExample() {
  const [a, b] = EXAMPLE.planners;
  $("family").value = EXAMPLE.family; $("map-seed").value = String(EXAMPLE.seed);
  $("map-width").value = String(EXAMPLE.width); $("map-height").value = String(EXAMPLE.height);
  $("planner-a").value = a; $("planner-b").value = b;
  chosenPlanners();
  status(`example: generating a ${EXAMPLE.family} map…`);
  let shown;
  try { shown = await generate(); } catch (err) { if (!state.occ) blankMap(); throw err; }
  if (!shown) return;  // the user moved on meanwhile
  status(`example: running ${a} and ${b}…`);
  if (!(await run())) return;  // the user moved on meanwhile
  $("intro").textContent =
    `An example to start from: a ${EXAMPLE.family} map (${EXAMPLE.width} × ${EXAMPLE.height}, ` +
    `seed ${EXAMPLE.seed}) with both planners already run. ${b} samples mostly inside the ` +
    `region its network predicts (orange), ${a} the whole map; the table says whether each ` +
    "met the target cost. Generate, upload or draw your own map, click a start and a goal, " +
    "and Run.";
  $("intro").hidden = false;
}

// The car example: a parking lot generated with poses for the car, then both car planners.
async function showCarExample() {
  const ex = CAR_EXAMPLE, [a, b] = ex.planners;
  setRobot(ex.robot);
  $("family").value = ex.family; $("map-seed").value = String(ex.seed);
  $("map-width").value = String(ex.width); $("map-height").value = String(ex.height);
  $("planner-a").value = a; $("planner-b").value = b;
  $("seed").value = "0"; $("budget").value = String(ex.budget);
  chosenPlanners();
  status(`car example: generating a ${ex.family} map…`);
  if (!(await generate())) return;
  status(`car example: running ${a} and ${b}…`);
  if (!(await run())) return;
  $("intro").textContent =
    `A car example: a ${ex.family} lot (${ex.width} × ${ex.height}, seed ${ex.seed}), a ` +
    `${ex.robot.footprint.length} × ${ex.robot.footprint.width} car turning on a radius of ` +
    `${ex.robot.turning_radius} cells, ${ex.robot.reverse ? "forward and reverse (Reeds–Shepp; reverse dashed)" : "forward only (Dubins)"}, parking in a free bay, ` +
    `with ${a} and ${b} run on it. Each path is drawn with the car's footprint along it ` +
    `(orange), over its tree; ${a} samples the region its network predicts, ${b} a corridor ` +
    "around the point robot's optimal path. Press on the map and drag to place a pose (the drag gives the " +
    "heading; a plain click keeps it), change the car, and Run.";
  $("intro").hidden = false;
}

function wire() {
  $("generate").onclick = () => guarded("generating", generate);
  $("blank").onclick = () => guarded("clearing", async () => blankMap());
  $("upload").onclick = () => guarded("uploading", upload);
  $("run").onclick = () => guarded("running", run);
  $("planner-b").onchange = () => { chosenPlanners(); };
  $("car-example").onclick = () => guarded("loading the car example", showCarExample);
  for (const el of document.querySelectorAll("input[name=robot]")) el.onchange = robotChanged;
  $("fp-kind").onchange = robotChanged;
  for (const id of ["car-radius", "car-reverse", "fp-length", "fp-width", "fp-offset", "fp-radius"]) {
    $(id).onchange = () => { clearResults(); draw(); };
  }
  for (const id of ["show-heat", "show-tree", "show-path", "show-optimal", "show-footprints"]) $(id).onchange = draw;
  // The problem PNG holds points: a car's reference points, without their headings.
  $("download-png").onclick = () => guarded("rendering", async () =>
    save(await api("/api/problem.png", pointProblemJSON(), true), "problem.png"));
  $("download-problem").onclick = () => guarded("saving", async () => save(json(problemJSON()), "problem.json"));
  $("download-result").onclick = () => guarded("saving", downloadResult);
  for (const k of [0, 1]) {
    const c = $("canvas-" + k);
    for (const type of ["pointerdown", "pointermove", "pointerup"]) c.addEventListener(type, onPointer);
  }
}

wire();
guarded("loading", init);
