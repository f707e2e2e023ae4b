// sketchbot page: describe -> watch the stages -> see scene and drawing -> edit in words -> download.
"use strict";

// What each stage is called on the page; which stages run, and in what order, the job's first event says.
const STAGE_NAMES = {
  language: "Reading the description", layout: "Laying out", scene: "Composing the scene",
  strokes: "Finding strokes", paths: "Planning the pen path", robot: "Planning the arm", export: "Writing files",
};
const FILES = [
  ["drawing.svg", "Drawing (SVG)"], ["program.mod", "ABB RAPID"], ["drawing.gcode", "G-code"],
  ["trajectory.json", "Trajectory (JSON)"], ["trajectory.csv", "Trajectory (CSV)"],
  ["scene.png", "Scene (PNG)"], ["preview.png", "Simulated drawing (PNG)"], ["scene.json", "Scene record"],
];

const $ = (id) => document.getElementById(id);
let current = null;      // the scene record shown
let player = null;       // pen-path playback timer
let busy = false;

function setBusy(on) {
  busy = on;
  for (const id of ["draw", "edit", "undo"]) $(id).disabled = on;
  document.body.classList.toggle("busy", on);
}

function showError(el, problem) {
  if (!problem) { el.hidden = true; el.textContent = ""; return; }
  el.textContent = problem.detail || problem.title || String(problem);
  el.hidden = false;
}

async function api(path, options = {}) {
  let resp;
  try {
    resp = await fetch(path, { headers: { "Content-Type": "application/json" }, ...options });
  } catch (err) {
    throw { title: "Network error", detail: "The server cannot be reached. Is sketchbot still running?" };
  }
  const type = resp.headers.get("Content-Type") || "";
  const body = type.includes("json") ? await resp.json() : await resp.text();
  if (!resp.ok) {
    if (resp.status === 429) {
      const wait = resp.headers.get("Retry-After") || "a few";
      throw { ...body, detail: `${body.detail || "The server is busy."} Try again in ${wait} s.` };
    }
    throw typeof body === "object" ? body : { detail: body };
  }
  return { status: resp.status, body };
}

// --- progress ------------------------------------------------------------------------------
function resetProgress() {
  $("stages").innerHTML = "";
  $("progress").hidden = false;
  $("panel-events").innerHTML = "<ol class='events' id='event-log'></ol>";
}

function listStages(stages) {
  // One row per stage, in the order the server runs them (from the job's "accepted" event).
  const list = $("stages");
  list.innerHTML = "";
  for (const stage of stages) {
    const name = STAGE_NAMES[stage] || stage;
    const li = document.createElement("li");
    li.id = `stage-${stage}`;
    const label = document.createElement("span");
    label.className = "name";
    label.textContent = name;
    const bar = document.createElement("progress");
    bar.max = 1;
    bar.value = 0;
    bar.setAttribute("aria-label", name);
    const secs = document.createElement("span");
    secs.className = "secs";
    li.append(label, bar, secs);
    list.appendChild(li);
  }
}

function onProgress(event) {
  const li = $(`stage-${event.stage}`);
  if (event.kind === "stage_started" && li) {
    li.classList.add("running");
    li.querySelector("progress").removeAttribute("value");
  } else if (event.kind === "stage_finished" && li) {
    li.classList.remove("running");
    li.classList.add("done");
    li.querySelector("progress").value = 1;
    li.querySelector(".secs").textContent = `${(event.seconds * 1000).toFixed(0)} ms`;
  } else if (event.kind === "stage_skipped" && li) {
    li.classList.add("skipped");
    li.querySelector(".secs").textContent = "not needed";
  } else if (event.kind === "supervisor_event") {
    const log = $("event-log");
    if (log) {
      const item = document.createElement("li");
      item.textContent = event.event;
      log.appendChild(item);
    }
  }
}

function follow(eventsUrl) {
  // Resolves with the final event (done or error) of one job: the events link of its 202 answer.
  return new Promise((resolve) => {
    const source = new EventSource(eventsUrl);
    const finish = (event) => { source.close(); resolve(event); };
    source.onmessage = (msg) => onProgress(JSON.parse(msg.data));
    source.addEventListener("accepted", (msg) => listStages(JSON.parse(msg.data).stages || []));
    for (const kind of ["stage_started", "stage_finished", "stage_skipped", "supervisor_event"]) {
      source.addEventListener(kind, (msg) => onProgress(JSON.parse(msg.data)));
    }
    source.addEventListener("done", (msg) => finish(JSON.parse(msg.data)));
    source.addEventListener("error", (msg) => {
      if (msg.data) finish(JSON.parse(msg.data));
      else finish({ kind: "lost" });
    });
    source.addEventListener("idle", (msg) => finish(JSON.parse(msg.data)));
  });
}

// --- drawing and rendering -----------------------------------------------------------------
async function render(scene) {
  current = scene;
  $("result").hidden = false;
  const bust = `?r=${scene.revision}`;
  $("scene-img").src = scene.links["scene.png"] + bust;
  const svgText = await (await fetch(scene.links["drawing.svg"])).text();
  $("drawing-frame").innerHTML = svgText;
  const svg = $("drawing-frame").querySelector("svg");
  if (svg) { svg.removeAttribute("width"); svg.removeAttribute("height"); svg.setAttribute("role", "img");
    svg.setAttribute("aria-label", "The line drawing the robot will draw"); }
  const d = scene.drawing || {};
  const parts = [];
  if (d.strokes !== undefined) parts.push(`${d.strokes} strokes`);
  if (d.pen_lifts !== undefined) parts.push(`${d.pen_lifts} pen lifts`);
  if (d.time_s !== undefined) parts.push(`${Math.round(d.time_s)} s to draw`);
  $("drawing-stats").textContent = parts.length ? `(${parts.join(", ")})` : "";
  $("warnings").hidden = !scene.warnings.length;
  $("warnings").textContent = scene.warnings.join(" ");
  renderBoxes(scene);
  renderFrames(scene);
  renderDRM(scene);
  renderLayout(scene);
  renderFidelity(scene);
  renderEvents(scene);
  renderDownloads(scene);
  await renderRevisions(scene);
  $("undo").disabled = busy || !scene.edits.length;
  $("play-status").textContent = "";
  // the 3-D arm (arm3d.js, a module that may load after this script) plays this revision's trajectory
  window.sketchbotScene = scene;
  document.dispatchEvent(new CustomEvent("sketchbot:scene", { detail: scene }));
}

function svgPen(svg) {
  // draws into an <svg>: mk(tag, attrs, text) appends a new SVG element and returns it (the Workcell and Tactile
  // tabs' plots; the page's Content-Security-Policy allows no data: images, so plots are SVG drawn here)
  const ns = "http://www.w3.org/2000/svg";
  return (tag, attrs, text) => {
    const n = document.createElementNS(ns, tag);
    for (const [k, v] of Object.entries(attrs)) n.setAttribute(k, v);
    if (text !== undefined) n.textContent = text;
    svg.appendChild(n);
    return n;
  };
}

function el(tag, attrs = {}, text = "") {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, v);
  if (text) node.textContent = text;
  return node;
}

function table(headers, rows) {
  const t = el("table");
  const head = el("tr");
  for (const h of headers) head.appendChild(el("th", { scope: "col" }, h));
  t.appendChild(el("thead")).appendChild(head);
  const body = t.appendChild(el("tbody"));
  for (const row of rows) {
    const tr = el("tr");
    row.forEach((cell, i) => tr.appendChild(el(i === 0 ? "th" : "td", i === 0 ? { scope: "row" } : {}, String(cell))));
    body.appendChild(tr);
  }
  return t;
}

function renderFrames(scene) {
  const panel = $("panel-frames");
  panel.innerHTML = "";
  const labelOf = Object.fromEntries(scene.entities.map((e) => [e.id, e]));
  const props = (id) => (labelOf[id] ? labelOf[id].properties.join(", ") : "");
  panel.appendChild(el("p", {}, `Context: ${scene.context}`));
  panel.appendChild(table(
    ["Agent", "Agent property", "Verb", "Relation", "Theme", "Theme property"],
    scene.frames.map((f) => [f.agent, props(f.agent) || "-", f.verb || "-", f.relation,
      f.themes.join(" and "), f.themes.map(props).filter(Boolean).join("; ") || "-"]),
  ));
  if (!scene.frames.length) panel.appendChild(el("p", { class: "muted" }, "No relations between objects were named."));
}

function renderDRM(scene) {
  const panel = $("panel-drm");
  panel.innerHTML = "";
  const ids = scene.drm.ids;
  panel.appendChild(table(["", ...ids], scene.drm.matrix.map((row, i) => [ids[i], ...row])));
  panel.appendChild(el("p", {}, `Placement order, f(DRM) ascending: ${scene.drm.order.join(" → ")}`));
}

function renderLayout(scene) {
  const panel = $("panel-layout");
  panel.innerHTML = "";
  panel.appendChild(table(["Object", "Label", "x", "y", "w", "h", "z"],
    scene.layout.objects.map((o) => [o.id, o.label, ...o.box.map((v) => v.toFixed(3)), o.z])));
  panel.appendChild(table(["Agent", "Relation", "Theme", "Satisfied"],
    scene.layout.relations.map((r) => [r.agent, r.relation, (r.themes || [r.theme]).join(" and "), r.satisfied ? "yes" : "no"])));
}

function renderFidelity(scene) {
  // Does the drawing show what the sentence says: each relation, how much of each object is seen, each facing,
  // words not drawn.
  const panel = $("panel-fidelity");
  panel.innerHTML = "";
  const report = scene.fidelity;
  if (!report) return;
  if (report.setting_alone) {
    // the text names a setting and nothing the library can draw (or an edit removed the last object)
    panel.appendChild(el("p", {}, `No object is drawn: the drawing is the ${scene.context} backdrop alone.`));
  }
  panel.appendChild(table(["Agent", "Relation", "Theme", "Shown", "Why"],
    report.relations.map((r) => [r.agent, r.relation, r.themes.join(" and "),
      r.shown ? "yes" : "no", r.why || ""])));
  panel.appendChild(table(["Object", "Label", "Visible"],
    report.objects.map((o) => [o.id, o.label, `${Math.round(o.visible_share * 100)} %`])));
  if (report.facings && report.facings.length) {
    // which way the text turns each object, and whether the drawing shows it (a picture facing the viewer cannot)
    panel.appendChild(table(["Agent", "Turned", "Toward", "Faces", "Shown", "Why"],
      report.facings.map((f) => [f.agent, f.away ? "away from" : "towards", f.toward || f.side || "",
        f.drawn || "the viewer", f.shown ? "yes" : "no", f.why || ""])));
  }
  if (report.not_drawn.length) {
    panel.appendChild(table(["Not drawn", "Why"], report.not_drawn.map((w) => [w.word, w.why])));
  }
}

function renderEvents(scene) {
  const panel = $("panel-events");
  panel.innerHTML = "";
  const list = el("ol", { class: "events", id: "event-log" });
  for (const event of scene.trace) list.appendChild(el("li", {}, event));
  panel.appendChild(list);
}

function renderBoxes(scene) {
  const svg = $("boxes");
  svg.innerHTML = "";
  for (const o of scene.layout.objects) {
    const [x, y, w, h] = o.box;
    const r = document.createElementNS("http://www.w3.org/2000/svg", "rect");
    Object.entries({ x, y, width: w, height: h }).forEach(([k, v]) => r.setAttribute(k, v));
    svg.appendChild(r);
    const t = document.createElementNS("http://www.w3.org/2000/svg", "text");
    t.setAttribute("x", x + 0.005); t.setAttribute("y", y + 0.03); t.textContent = o.id;
    svg.appendChild(t);
  }
  svg.classList.toggle("on", $("show-boxes").checked);
}

function renderDownloads(scene) {
  const box = $("downloads");
  box.innerHTML = "";
  box.appendChild(el("span", { class: "muted" }, `Revision ${scene.revision}:`));
  for (const [name, title] of FILES) {
    const a = el("a", { href: scene.links[name], download: "", class: "button" }, title);
    box.appendChild(a);
  }
}

async function renderRevisions(scene) {
  const panel = $("panel-revisions");
  panel.innerHTML = "";
  try {
    const { body } = await api(scene.links.revisions);
    const list = el("ol", { class: "revisions" });
    for (const r of body.revisions) {
      const li = el("li");
      const what = r.action === "create" ? "created" : r.action === "undo" ? "undo" : `“${r.edit_text}”`;
      const button = el("button", { type: "button", class: "link" }, `Revision ${r.revision}: ${what}`);
      button.addEventListener("click", async () => render((await api(r.links.self)).body));
      if (r.revision === scene.revision) li.classList.add("current");
      li.appendChild(button);
      list.appendChild(li);
    }
    panel.appendChild(list);
  } catch (problem) {
    panel.appendChild(el("p", { class: "error" }, problem.detail || "Revisions are not available."));
  }
}

function playPenPath() {
  // With a trajectory loaded, arm3d.js plays the pen path on the arm's clock; this is the fallback without it.
  if (window.sketchbotArm && window.sketchbotArm.ready) return;
  const svg = $("drawing-frame").querySelector("svg");
  if (!svg) return;
  const paths = [...svg.querySelectorAll("path, polyline")];
  if (player) { clearInterval(player); player = null; }
  // The strokes are non-scaling, so their dashes are measured on screen: scale the path lengths.
  const ctm = svg.getScreenCTM();
  const scale = ctm ? Math.hypot(ctm.a, ctm.b) : 1;
  for (const p of paths) {
    const len = p.getTotalLength() * scale + 2;
    p.style.transition = "none";
    p.style.strokeDasharray = `${len}`;
    p.style.strokeDashoffset = `${len}`;
  }
  const finish = (p) => { p.style.strokeDasharray = ""; p.style.strokeDashoffset = ""; p.style.transition = ""; };
  let i = 0;
  const perTick = Math.max(1, Math.ceil(paths.length / 200));
  $("play-status").textContent = "drawing…";
  player = setInterval(() => {
    for (let k = 0; k < perTick && i < paths.length; k++, i++) {
      const p = paths[i];
      p.style.transition = "stroke-dashoffset 0.15s linear";
      p.style.strokeDashoffset = "0";
      p.addEventListener("transitionend", () => finish(p), { once: true });
    }
    if (i >= paths.length) {
      clearInterval(player); player = null;
      setTimeout(() => { paths.forEach(finish); $("play-status").textContent = "done"; }, 200);
    }
  }, 25);
}

// --- actions -------------------------------------------------------------------------------
async function draw(event) {
  event.preventDefault();
  if (busy) return;
  const text = $("text").value.trim();
  showError($("describe-error"), null);
  if (!text) { showError($("describe-error"), { detail: "Describe a scene first, e.g. “a cat sits on a sofa”." }); $("text").focus(); return; }
  const seed = Number($("seed").value || 0);
  setBusy(true);
  resetProgress();
  try {
    const { body } = await api("/api/scenes?wait=false", { method: "POST", body: JSON.stringify({ text, seed }) });
    const final = await follow(body.links.events);
    const { status, body: scene } = await api(`/api/scenes/${body.id}`);
    if (status === 202) throw { detail: "The scene is still being made; try reloading in a moment." };
    if (final.kind === "error") throw final;
    history.replaceState(null, "", `#${scene.id}`);
    await render(scene);
  } catch (problem) {
    showError($("describe-error"), problem);
    $("text").focus();
  } finally {
    setBusy(false);
    if (current) $("undo").disabled = !current.edits.length;
  }
}

async function applyEdit(event) {
  event.preventDefault();
  if (busy || !current) return;
  const text = $("edit-text").value.trim();
  showError($("edit-error"), null);
  if (!text) { showError($("edit-error"), { detail: "Say what to change, e.g. “make the dog bigger”." }); return; }
  setBusy(true);
  resetProgress();
  try {
    const { body: accepted } = await api(current.links.edits + "?wait=false", { method: "POST", body: JSON.stringify({ text }) });
    const final = await follow(accepted.links.events);
    if (final.kind === "error") throw final;
    // the revision this edit made (others may have edited the scene since)
    const { body } = await api(`/api/scenes/${current.id}/revisions/${final.revision}`);
    $("edit-text").value = "";
    await render(body);
  } catch (problem) {
    showError($("edit-error"), problem);
    $("edit-text").focus();
  } finally {
    setBusy(false);
    if (current) $("undo").disabled = !current.edits.length;
  }
}

async function undo() {
  if (busy || !current) return;
  showError($("edit-error"), null);
  setBusy(true);
  try {
    const { body } = await api(current.links.undo, { method: "POST" });
    await render(body);
  } catch (problem) {
    showError($("edit-error"), problem);
  } finally {
    setBusy(false);
    if (current) $("undo").disabled = !current.edits.length;
  }
}

function setupTabs(tablist) {
  // One group of tabs (the Drawing / Workcell views, the drawing's details): arrow keys move within the group.
  const tabs = [...tablist.querySelectorAll("[role=tab]")];
  const select = (tab) => {
    for (const t of tabs) {
      const on = t === tab;
      t.setAttribute("aria-selected", String(on));
      t.tabIndex = on ? 0 : -1;
      $(t.getAttribute("aria-controls")).hidden = !on;
    }
    tab.focus();
  };
  tabs.forEach((tab, i) => {
    tab.addEventListener("click", () => select(tab));
    tab.addEventListener("keydown", (e) => {
      if (e.key === "ArrowRight") select(tabs[(i + 1) % tabs.length]);
      if (e.key === "ArrowLeft") select(tabs[(i - 1 + tabs.length) % tabs.length]);
    });
  });
}

async function restore() {
  const id = location.hash.slice(1);
  if (!/^[0-9a-f]{16}$/.test(id)) return;
  try {
    const { status, body } = await api(`/api/scenes/${id}`);
    if (status === 200) { $("text").value = body.text; $("seed").value = body.seed; await render(body); }
  } catch (problem) { /* an old link: start fresh */ }
}

$("describe-form").addEventListener("submit", draw);
$("edit-form").addEventListener("submit", applyEdit);
$("undo").addEventListener("click", undo);
$("play").addEventListener("click", playPenPath);
$("show-boxes").addEventListener("change", () => $("boxes").classList.toggle("on", $("show-boxes").checked));
$("text").addEventListener("input", () => { $("count").textContent = `${$("text").value.length} / 2000`; });
$("text").addEventListener("keydown", (e) => { if (e.key === "Enter" && (e.ctrlKey || e.metaKey)) draw(e); });
for (const tablist of document.querySelectorAll("[role=tablist]")) setupTabs(tablist);
restore();
