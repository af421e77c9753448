// The rpnn planning page: a map, a start and a goal, one or two planners side by side.
// Plain JavaScript against the JSON API of rpnn serve (documented at /api).
"use strict";

const COLORS = {
  free: [255, 255, 255], obstacle: [20, 20, 20], heat: [255, 140, 0],
  tree: "rgba(70, 110, 200, 0.55)", path: "#e6007e", optimal: "#1a9e3a",
  start: "#e02020", goal: "#1f3fe0",
};
const DISPLAY_PX = 448;  // canvas side on the page (CSS pixels)

// The first view: a generated problem where the predicted region visibly helps, with both
// planners already run on the page's default settings (seed 0, 5 000 samples, 1.03 c*). On
// this city map RRT* ends above 1.03 c* (for every seed 0-9) while RPNN-RRT* meets it in a
// fraction of the samples; tests/test_serve_browser.py checks it against the library.
const EXAMPLE = { family: "city", width: 128, height: 128, seed: 5,
                  planners: ["rrt-star", "rpnn-rrt-star"] };

const state = {
  width: 0, height: 0, occ: null,  // occ: Uint8Array (H * W), 1 = obstacle, row-major
  start: null, goal: null,         // [x, y] in cell units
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

function problemJSON() {
  if (!state.start || !state.goal) throw new Error("place a start and a goal on the map first (click it)");
  return { map: packMap(), start: state.start, goal: state.goal };
}

// ------------------------------------------------------------------------ the state

function clearResults() {
  state.epoch += 1;
  state.cStar = null; state.optimal = null;
  state.results = [null, null]; state.heat = [null, null];
  renderPanel();
}

function setMap(m, start, goal) {
  state.width = m.width; state.height = m.height; state.occ = unpackBits(m);
  state.start = start; state.goal = goal;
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
  if (res && res.path.length && $("show-path").checked) polyline(ctx, toPx(res.path), COLORS.path, 3);
  const r = Math.max(6, 1.2 * s);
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
  if (ev.type === "pointerdown" && (t === "start" || t === "goal")) {
    const snapped = [Math.floor(p[0]) + 0.5, Math.floor(p[1]) + 0.5];  // a cell centre
    state[t] = snapped;
    if (t === "start") document.querySelector("input[name=tool][value=goal]").checked = true;
    clearResults(); draw();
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
  $("c-star").textContent = state.cStar ? `c* = ${state.cStar.toFixed(2)} (exact optimum)` : "";
}

// ---------------------------------------------------------------------------- runs

function chosenPlanners() {
  const names = [$("planner-a").value, $("planner-b").value];
  $("view-1").hidden = !names[1];
  return names;
}

const plannerInfo = (name) => state.planners.find((p) => p.name === name) || {};

// Runs the chosen planners; true when their answers are shown (false when the problem
// changed while they ran: those answers are dropped).
async function run() {
  const problem = problemJSON();
  const names = chosenPlanners();
  clearResults(); draw();
  const epoch = state.epoch;
  const oracle = await api("/api/oracle", { problem });
  if (epoch !== state.epoch) return false;
  state.cStar = oracle.cost; state.optimal = oracle.path;
  const settings = {
    seed: intValue("seed"), bias: floatValue("bias"), max_samples: intValue("budget"),
    epsilon: floatValue("epsilon"), c_star: oracle.cost, guidance: $("guidance").value,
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
  const res = await api("/api/maps/generate", {
    family: $("family").value, width: intValue("map-width"), height: intValue("map-height"),
    seed: intValue("map-seed"),
  });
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
  fill($("planner-a"), names, false);
  fill($("planner-b"), names, true);
  if (names.includes("rpnn-rrt-star")) $("planner-b").value = "rpnn-rrt-star";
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

function wire() {
  $("generate").onclick = () => guarded("generating", generate);
  $("blank").onclick = () => guarded("clearing", async () => blankMap());
  $("upload").onclick = () => guarded("uploading", upload);
  $("run").onclick = () => guarded("running", run);
  $("planner-b").onchange = () => { chosenPlanners(); };
  for (const id of ["show-heat", "show-tree", "show-path", "show-optimal"]) $(id).onchange = draw;
  $("download-png").onclick = () => guarded("rendering", async () =>
    save(await api("/api/problem.png", problemJSON(), true), "problem.png"));
  $("download-problem").onclick = () => guarded("saving", async () => save(json(problemJSON()), "problem.json"));
  $("download-result").onclick = () => guarded("saving", downloadResult);
  for (const k of [0, 1]) {
    const c = $("canvas-" + k);
    for (const type of ["pointerdown", "pointermove", "pointerup"]) c.addEventListener(type, onPointer);
  }
}

wire();
guarded("loading", init);
