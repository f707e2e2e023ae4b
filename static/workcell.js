// sketchbot page, Workcell tab: start a session on a scenario -> give commands -> watch the robot (camera, DES
// events, plan and DRM, V(k)) -> disturb it as a co-worker would. Uses $, el, table, api, showError of app.js.
"use strict";

const wc = {
  session: null,       // the session (GET /api/workcell/sessions/{id})
  scenarios: {},       // name -> scenario
  source: null,        // the EventSource of the session
  running: false,
  monitor: [],         // V(k) records of the command running (or the last one)
  pictureTimer: null,
  logged: 0,
  lastSeq: -1,         // the last event of the stream
};
const WC_LOG_MAX = 400;  // lines kept in the event log (the recorded run has everything)

function wcBusy(on) {
  wc.running = on;
  $("wc-run").disabled = on;
  $("wc-status").classList.toggle("running", on);
}

async function wcLoadScenarios() {
  if (Object.keys(wc.scenarios).length) return;
  try {
    const { body } = await api("/api/workcell/scenarios");
    const select = $("wc-scenario");
    select.innerHTML = "";
    for (const s of body.scenarios) {
      wc.scenarios[s.name] = s;
      select.appendChild(el("option", { value: s.name }, s.name.replaceAll("_", " ")));
    }
    wcShowSummary();
  } catch (problem) {
    showError($("wc-start-error"), problem);
  }
}

function wcShowSummary() {
  const s = wc.scenarios[$("wc-scenario").value];
  $("wc-summary").textContent = s ? `${s.summary}${s.seeded ? " (drawn from the seed)" : ""}` : "";
}

async function wcStart(event) {
  event.preventDefault();
  showError($("wc-start-error"), null);
  const scenario = $("wc-scenario").value;
  const seed = Number($("wc-seed").value || 0);
  $("wc-start").disabled = true;
  $("wc-session").textContent = "building the tabletop…";
  try {
    if (wc.session) await wcClose();
    const { body } = await api("/api/workcell/sessions", { method: "POST", body: JSON.stringify({ scenario, seed }) });
    wc.session = body;
    wc.monitor = [];
    $("wc-live").hidden = false;
    $("wc-log").innerHTML = "";
    $("wc-talk").innerHTML = "";  // a new session has a conversation of its own
    $("wc-mode").textContent = "action execution";
    $("wc-mode").className = "wc-mode";
    wc.logged = 0;
    $("wc-disturb-note").textContent = "";
    showError($("wc-error"), null);
    $("wc-command").value = wc.scenarios[scenario] ? wc.scenarios[scenario].command : "";
    $("wc-session").textContent = `session ${body.id}`;
    $("wc-record").href = body.links.run;
    $("wc-status").textContent = "Ready.";
    wcRenderState(body);
    wcRenderPlan(null);
    wcPlot();
    wcRefreshPicture();
    wcFollow();
  } catch (problem) {
    $("wc-session").textContent = "";
    showError($("wc-start-error"), problem);
  } finally {
    $("wc-start").disabled = false;
  }
}

async function wcClose() {
  if (wc.source) { wc.source.close(); wc.source = null; }
  const old = wc.session;
  wc.session = null;
  try { await fetch(old.links.self, { method: "DELETE" }); } catch (err) { /* closed already */ }
}

// --- the event stream -------------------------------------------------------------------------
const WC_KINDS = ["opened", "command_started", "des", "plan", "v", "disturbance", "camera", "command_finished",
  "closed"];

function wcFollow() {
  const source = new EventSource(`${wc.session.links.events}?follow=true`);
  wc.source = source;
  for (const kind of WC_KINDS) {
    source.addEventListener(kind, (msg) => wcOnEvent(JSON.parse(msg.data)));
  }
  // the stream ends when the session has been quiet for a while: EventSource reconnects by itself and resumes
  // after the last event id (a closed session answers 404, and it stops)
}

function wcOnEvent(e) {
  wc.lastSeq = e.seq;
  if (e.kind === "des") {
    wcLog(`${e.time.toFixed(2)} s`, e.event, `${e.source} → ${e.target}${e.detail ? "  " + e.detail : ""}`,
      e.event.startsWith("exception") ? "exception" : e.enabled ? "" : "disabled");
  } else if (e.kind === "plan") {
    wcLog(`${e.time.toFixed(2)} s`, `plan ${e.index}`, `${e.reason}: ${e.operations.map((o) => o.text).join(", ")}`,
      "plan");
    wcRenderPlan(e);
  } else if (e.kind === "v") {
    wc.monitor.push(e);
    wcLog(`${e.time.toFixed(2)} s`, `V(${e.k})`, `${e.v}${e.replan ? "  ΔV > 0: replan" : ""}`, "v");
    wcPlot();
  } else if (e.kind === "disturbance") {
    wcLog(`${e.time.toFixed(2)} s`, e.disturbance, e.note, "disturbance");
  } else if (e.kind === "camera") {
    wcRefreshPicture();
    if (e.facts) wcRenderFacts(e.facts);
    $("wc-time").textContent = `(t = ${e.time.toFixed(2)} s)`;
  } else if (e.kind === "command_started") {
    wc.monitor = [];
    wcPlot();
    wcLog("", "command", `“${e.text}”`, "command");
    wcTalk("you", e.text, "you");
    $("wc-status").textContent = `Running “${e.text}”…`;
    wcBusy(true);
  } else if (e.kind === "command_finished") {
    wcFinished(e);
  } else if (e.kind === "opened") {
    wcLog("0.00 s", "opened", `${e.scenario}, seed ${e.seed}`, "");
  } else if (e.kind === "closed") {
    wcLog("", "closed", e.reason, "");
    $("wc-status").textContent = `The session was closed (${e.reason}). Start a new one.`;
    if (wc.source) { wc.source.close(); wc.source = null; }
    wcBusy(false);
    $("wc-run").disabled = true;
  }
}

async function wcFinished(e) {
  wcBusy(false);
  if (e.reply) { await wcReplied(e); return; }
  const words = { succeeded: "Done", failed: "Failed", question: "Question", refused: "Refused", busy: "Busy" };
  const extra = e.status === "succeeded" || e.status === "failed"
    ? ` (${e.sim_seconds.toFixed(1)} s simulated, ${e.replans} replans, ${e.exceptions} exceptions)` : "";
  const asked = e.status === "question" || e.status === "refused";
  const message = e.message.replace(/^done:?\s*/, "");  // "done: In(x,gripper) ∧ ..." -> the goal states
  $("wc-status").textContent = asked ? `${words[e.status]} (see below).` : `${words[e.status] || e.status}: ${message}${extra}`;
  if (asked) showError($("wc-error"), { detail: e.message });
  wcLog("", e.status, e.message, e.status === "succeeded" ? "ok" : "exception");
  $("wc-live").dataset.finished = String(e.seq);
  wcRefreshPicture(true);
  await wcRefreshState();
}

// --- the conversation and the knowledge base (chapter 3) ----------------------------------------
async function wcReplied(e) {
  const r = e.reply;
  wcTalk("robot", r.text, `robot ${r.status}`);
  const mode = $("wc-mode");
  mode.textContent = r.mode;
  mode.className = `wc-mode ${r.mode === "teaching and learning" ? "teaching" : r.mode === "query" ? "query" : ""}`;
  const extra = e.sim_seconds ? ` (${e.sim_seconds.toFixed(1)} s simulated)` : "";
  const words = { done: "Done", learned: "Learned", question: "Question", failed: "Failed", refused: "Refused",
    cancelled: "Cancelled" };
  const said = r.text.replace(/^done:?\s*/, "");  // "done: In(x,gripper) ∧ ..." -> the goal states
  $("wc-status").textContent = `${words[r.status] || r.status}: ${said}${r.status === "done" ? extra : ""}`;
  // a reference the camera cannot match, a step that failed: an error; "show me step by step?" is a question
  const wrong = r.status === "failed" || r.status === "refused" || (r.status === "question" && e.status === "question");
  showError($("wc-error"), wrong ? { detail: r.text } : null);
  wcLog("", r.status, r.text, r.status === "done" || r.status === "learned" ? "ok" : wrong ? "exception" : "");
  $("wc-live").dataset.finished = String(e.seq);
  if (r.status === "learned") await wcLoadSkills();
  wcRefreshPicture(true);
  await wcRefreshState();
}

function wcTalk(who, text, cls) {
  const talk = $("wc-talk");
  const li = el("li", { class: cls });
  li.appendChild(el("b", {}, who === "you" ? "You: " : "Robot: "));
  li.appendChild(document.createTextNode(text));
  talk.appendChild(li);
  while (talk.children.length > WC_LOG_MAX) talk.removeChild(talk.firstChild);
  talk.scrollTop = talk.scrollHeight;
}

async function wcLoadSkills() {
  try {
    const { body } = await api("/api/workcell/skills");
    const rows = $("wc-skills");
    rows.innerHTML = "";
    for (const s of [...body.taught, ...body.primitives]) {
      const tr = el("tr", { "data-key": s.key });
      tr.appendChild(el("td", {}, s.name));
      tr.appendChild(el("td", { class: "states" }, s.describe));
      const from = s.source === "primitive" ? "pre-programmed"
        : `${s.source}${s.record.steps.length ? `: ${s.record.steps.join("; ")}` : ""}`;
      tr.appendChild(el("td", {}, from));
      const actions = tr.appendChild(el("td"));
      if (s.source !== "primitive") {
        const rename = actions.appendChild(el("button", { type: "button", "aria-label": `Rename ${s.name}` }, "Rename"));
        rename.addEventListener("click", () => wcRenameSkill(s));
        const forget = actions.appendChild(el("button", { type: "button", "aria-label": `Delete ${s.name}` }, "Delete"));
        forget.addEventListener("click", () => wcDeleteSkill(s));
      }
      rows.appendChild(tr);
    }
    $("wc-kb-note").textContent = body.taught.length ? ""
      : "Nothing taught yet: give a command the robot does not know, answer “yes”, and show it step by step.";
  } catch (problem) {
    $("wc-kb-note").textContent = problem.detail || "The knowledge base cannot be read.";
  }
}

async function wcRenameSkill(s) {
  const name = window.prompt(`New name for “${s.name}” (a command asks for it by this name):`, s.name);
  if (name === null || name.trim() === s.name) return;
  try {
    await api(s.links.self, { method: "PATCH", body: JSON.stringify({ name }) });
    $("wc-kb-note").textContent = `Renamed to “${name.trim()}”.`;
  } catch (problem) {
    $("wc-kb-note").textContent = problem.detail || "Not renamed.";
    return;
  }
  await wcLoadSkills();
}

async function wcDeleteSkill(s) {
  if (!window.confirm(`Forget the skill “${s.name}”?`)) return;
  try {
    await api(s.links.self, { method: "DELETE" });
  } catch (problem) {
    $("wc-kb-note").textContent = problem.detail || "Not deleted.";
    return;
  }
  await wcLoadSkills();
  $("wc-kb-note").textContent = `Forgot “${s.name}”.`;
}

function wcLog(when, what, text, cls) {
  const log = $("wc-log");
  const li = el("li", cls ? { class: cls } : {});
  li.appendChild(el("span", { class: "t" }, when));
  li.appendChild(el("b", {}, what));
  li.appendChild(document.createTextNode(" " + text));
  log.appendChild(li);
  wc.logged += 1;
  while (log.children.length > WC_LOG_MAX) log.removeChild(log.firstChild);
  log.scrollTop = log.scrollHeight;
}

// --- state, camera, plan, V(k) -----------------------------------------------------------------
async function wcRefreshState() {
  if (!wc.session) return;
  try {
    const { body } = await api(wc.session.links.self);
    wcRenderState(body);
    if (body.plan) wcRenderPlan(body.plan);
  } catch (problem) { /* closed meanwhile: the closed event says so */ }
}

function wcRenderState(s) {
  wcRenderFacts(s.facts);
  $("wc-time").textContent = `(t = ${s.time.toFixed(2)} s)`;
  for (const id of ["wc-object", "wc-other"]) {
    const select = $(id);
    const keep = select.value;
    select.innerHTML = "";
    for (const o of s.objects) select.appendChild(el("option", { value: o.id }, `${o.id} (${o.words})`));
    if ([...select.options].some((o) => o.value === keep)) select.value = keep;
  }
  if ($("wc-other").options.length > 1 && $("wc-other").value === $("wc-object").value) $("wc-other").selectedIndex = 1;
}

function wcRenderFacts(facts) {
  const list = $("wc-facts");
  list.innerHTML = "";
  // the adjacency of every pair is noise next to On / In / the gripper: shown as a count
  const adjacent = facts.filter((f) => f.startsWith("Adjacent("));
  for (const f of facts.filter((f) => !f.startsWith("Adjacent("))) list.appendChild(el("li", {}, f));
  if (adjacent.length) list.appendChild(el("li", { class: "muted" }, `${adjacent.length / 2} Adjacent pairs`));
}

function wcRefreshPicture(now = false) {
  // at most a picture every 300 ms: events come in bursts; ``now``: the picture after the command ended, at once
  if (now && wc.pictureTimer) { clearTimeout(wc.pictureTimer); wc.pictureTimer = null; }
  if (wc.pictureTimer || !wc.session) return;
  wc.pictureTimer = setTimeout(() => {
    wc.pictureTimer = null;
    if (!wc.session) return;
    // during a command the server has the front view only (the worker renders it between events)
    const view = wc.running ? "front" : $("wc-view").value;
    const img = $("wc-camera");
    const asked = String(wc.lastSeq);
    img.dataset.asked = asked;  // the last event seen when the picture was asked for (data-shown: on screen)
    img.onload = () => { img.dataset.shown = asked; };
    img.src = `${wc.session.links.camera}?view=${view}&t=${Date.now()}`;
  }, now ? 0 : 300);
}

function wcRenderPlan(plan) {
  const box = $("wc-plan");
  box.innerHTML = "";
  if (!plan) { box.appendChild(el("p", { class: "muted" }, "No plan yet.")); return; }
  box.appendChild(el("p", {}, `Plan ${plan.index} (${plan.reason}): goal ${plan.goal.join(" ∧ ") || "-"}`));
  const ops = el("ol", { class: "wc-ops" });
  for (const o of plan.operations) ops.appendChild(el("li", {}, `${o.text}${o.phase === 1 ? "  (phase I)" : ""}`));
  box.appendChild(ops);
  if (plan.objects.length) {
    const ids = plan.objects;
    box.appendChild(el("p", { class: "muted" }, "DRM_goal (f = f(DRM_error), subtasks by f ascending)"));
    box.appendChild(table(["", ...ids, "f"], plan.drm_goal.map((row, i) => [ids[i], ...row, plan.f[i]])));
    box.appendChild(el("p", {}, `Order: ${plan.order.join(" → ")}`));
  }
}

function wcPlot() {
  // V(k) of the running (or last) command, as a step line over k; one colour per plan (a replan starts a new one)
  const svg = $("wc-vplot");
  svg.innerHTML = "";
  const mk = svgPen(svg);
  const W = 320, H = 132, L = 34, R = 8, T = 8, B = 34;
  mk("line", { x1: L, y1: H - B, x2: W - R, y2: H - B, class: "axis" });
  mk("line", { x1: L, y1: T, x2: L, y2: H - B, class: "axis" });
  const points = wc.monitor;
  if (!points.length) { mk("text", { x: L + 8, y: H / 2, class: "muted" }, "V(k) appears after the first plan"); return; }
  const vmax = Math.max(1, ...points.map((p) => p.v));
  const n = points.length;
  const x = (i) => L + (n === 1 ? 0 : (i / (n - 1)) * (W - L - R));
  const y = (v) => H - B - (v / vmax) * (H - T - B);
  mk("text", { x: L - 4, y: T + 8, class: "tick", "text-anchor": "end" }, String(Math.round(vmax)));
  mk("text", { x: L - 4, y: H - B, class: "tick", "text-anchor": "end" }, "0");
  mk("text", { x: L, y: H - 4, class: "tick" }, "k: subtasks done (a replan starts again at 0)");
  let plan = null, d = "";
  points.forEach((p, i) => {
    if (p.plan !== plan) {
      if (d) mk("polyline", { points: d, class: `vline plan${plan % 4}` });
      plan = p.plan; d = "";
    }
    d += `${x(i).toFixed(1)},${y(p.v).toFixed(1)} `;
  });
  if (d) mk("polyline", { points: d, class: `vline plan${plan % 4}` });
  points.forEach((p, i) => {
    mk("circle", { cx: x(i).toFixed(1), cy: y(p.v).toFixed(1), r: 3, class: p.replan ? "vdot replan" : "vdot" });
    mk("text", { x: x(i).toFixed(1), y: H - B + 13, class: "tick", "text-anchor": "middle" }, String(p.k));
  });
}

// --- actions ---------------------------------------------------------------------------------
async function wcCommand(event) {
  event.preventDefault();
  if (!wc.session || wc.running) return;
  showError($("wc-error"), null);
  const text = $("wc-command").value.trim();
  if (!text) { showError($("wc-error"), { detail: "Say what the robot should do, e.g. “grasp the orange block”." }); return; }
  wcBusy(true);
  try {
    // said to the interaction manager (chapter 3): taught skills, chapter 2 commands, primitives, and lessons
    await api(`${wc.session.links.say}?wait=false`, {
      method: "POST", body: JSON.stringify({ text, scripted: $("wc-scripted").checked }),
    });
    // the outcome arrives as the command_finished event
  } catch (problem) {
    wcBusy(false);
    showError($("wc-error"), problem);
  }
}

async function wcDisturb(kind) {
  if (!wc.session) return;
  const body = { kind };
  if (["swap", "move", "knock_off"].includes(kind)) body.object = $("wc-object").value;
  if (kind === "swap") body.other = $("wc-other").value;
  $("wc-disturb-note").textContent = "…";
  try {
    const { body: done } = await api(wc.session.links.disturbances, { method: "POST", body: JSON.stringify(body) });
    $("wc-disturb-note").textContent = done.applied === "now" ? done.note : `${kind}: ${done.note}`;
    if (done.applied === "now") { wcRefreshPicture(); await wcRefreshState(); }
  } catch (problem) {
    $("wc-disturb-note").textContent = problem.detail || "refused";
  }
}

$("wc-start-form").addEventListener("submit", wcStart);
$("wc-command-form").addEventListener("submit", wcCommand);
$("wc-scenario").addEventListener("change", wcShowSummary);
$("wc-view").addEventListener("change", () => wcRefreshPicture(true));
for (const button of document.querySelectorAll("[data-disturb]")) {
  button.addEventListener("click", () => wcDisturb(button.dataset.disturb));
}
$("tab-view-workcell").addEventListener("click", wcLoadScenarios);
$("tab-view-workcell").addEventListener("click", wcLoadSkills);
if (location.hash === "#workcell") { $("tab-view-workcell").click(); }
